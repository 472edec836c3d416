#!/bin/bash
# The second half of the bad-input catalogue (bad_input.tsv): the cases that do not expect
# exit 3 — command lines, terminals, outputs that cannot be written. See bad_input.sh.
BAD_INPUT_PART=options exec bash "$(dirname "$0")/bad_input.sh" "$@"
