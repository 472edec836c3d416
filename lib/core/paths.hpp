// Where the tools find their data (built-in wheels, gnuplot scripts).
#pragma once
#include <string>

namespace ew {

// The eulerwheel data directory: $EULERWHEEL_SHARE if set; else <exe>/../share/eulerwheel
// when installed; else the source tree's share/eulerwheel (running from a build tree).
std::string share_dir();

}  // namespace ew
