#!/bin/bash
# SLEPc's PEP (bench/bench_pep: TOAR, shift-and-invert, on the whole unreduced QEP) against the
# serial campbell's reduced-basis method, on a coarse 3-D wheel (8,424 DOF) at 300 km/h, roots
# below 2 kHz, 1 and 2 MPI ranks: an independent method. PEP, asked for as many eigenvalues
# as the certificate counts in (-omega_max, omega_max), finds them all in the band, and its
# roots above 1 Hz are the serial ones, one for one, to within the serial error bound plus
# 1e-8 relative (PEP's own tolerance; measured 1.1e-9 on one rank, 7e-9 on two,
# bench/RESULTS-slepc.md). Run by ctest
# only when the backend is built (EW_SLEPC).
. "$(dirname "$0")/../cli/lib.sh"
require profile2mesh extrude3d assemble campbell matinfo
: "${EW_BENCH:?EW_BENCH must name the directory of bench_pep}"
[ -x "$EW_BENCH/bench_pep" ] || { echo "FAIL: $EW_BENCH/bench_pep is missing"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export EW_HUGE_PAGES=0

dump() { matinfo --dump --var "$1" "$2" | tail -n +3; }

profile2mesh --size 40 | extrude3d --sectors 24 | assemble --model fe3d -o wheel.mat || fail "wheel matrices"
run_ok "serial campbell" -- campbell --speed 300 --fmax 2000 -i wheel.mat -o serial.mat
# Certified, the serial count is twice the roots it reports (each at +-omega; rigid ones
# double zeros).
[ "$(dump certified_points serial.mat | tr -d ' ')" = 1 ] && pass || fail "the serial speed is not certified"
serial_count=$(($(dump root_omega serial.mat | wc -l) * 2))
# The serial roots away from zero: frequency [Hz] and error bound [Hz].
paste <(dump root_omega serial.mat) <(dump root_error_hz serial.mat) |
    awk '$1 != 0 { printf "%.12g %s\n", ($1 < 0 ? -$1 : $1) / 6.283185307179586, $2 }' | sort -g > serial.txt
[ -s serial.txt ] && pass || fail "no serial roots"
for np in 1 2; do
    run_ok "bench_pep, $np ranks" -- mpirun -np $np "$EW_BENCH/bench_pep" -i wheel.mat --speed 300 --fmax 2000
    cp run.out pep$np.txt
    # The certificate (the distributed inertia) is the serial one, and PEP found that many.
    cert=$(sed -nE 's/^# found ([0-9]+) roots in the band \(certificate ([0-9]+)\).*/\2/p' pep$np.txt)
    found=$(sed -nE 's/^# found ([0-9]+) roots in the band.*/\1/p' pep$np.txt)
    [ -n "$cert" ] && [ "$cert" = "$serial_count" ] && [ "$found" = "$cert" ] && pass ||
        fail "$np ranks: certificate '$cert' (serial '$serial_count'), PEP found '$found'"
    awk '!/^#|^speed/ && $2 > 1 { print $2 }' pep$np.txt | sort -g > f$np.txt
    [ "$(wc -l < f$np.txt)" = "$(wc -l < serial.txt)" ] && pass ||
        fail "$np ranks: $(wc -l < f$np.txt) PEP roots above 1 Hz, $(wc -l < serial.txt) serial"
    paste serial.txt f$np.txt | awk '{ d = $3 - $1; if (d < 0) d = -d; r = d / $1; if (r > w) w = r
            if (d > $2 + 1e-8 * $1) { print "root " NR ": serial " $1 " Hz (bound " $2 "), PEP " $3; bad = 1 } }
        END { printf "%.1e\n", w > "worst.txt"; exit bad }' > diff.txt && pass ||
        { fail "$np ranks: the roots differ:"; show diff.txt; }
    note "$np ranks: worst relative difference to the serial roots $(cat worst.txt)"
done
finish
