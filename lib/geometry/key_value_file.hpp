// The "key = value" data files of share/eulerwheel (wheels, wheelsets): '#' starts a
// comment, one key per line, every key at most once. Errors say "SOURCE:LINE: what".
#pragma once
#include "core/errors.hpp"

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace ew::geometry {

class KeyValues {
public:
    // Reads the whole stream. DataError on a line that is not "key = value", an empty
    // value, a key given twice or a key not in `known`.
    KeyValues(std::istream& in, std::string source, const std::vector<std::string>& known);

    bool has(const std::string& key) const { return entries_.count(key) > 0; }
    const std::string& value(const std::string& key) const;  // DataError "missing key" if absent
    int line_of(const std::string& key) const;               // 0 when absent
    // The numbers of the keys present (DataError naming the key if one is not a finite
    // number in `unit`); keys absent are left alone.
    void read_numbers(const std::map<std::string, double*>& numeric, const std::string& unit) const;
    // DataError unless every key of `keys` is present.
    void require(const std::vector<std::string>& keys) const;
    DataError error(int line, const std::string& what) const;
    const std::string& source() const { return source_; }

private:
    std::string source_;
    std::map<std::string, std::pair<std::string, int>> entries_;  // key -> (value, line)
};

// A value as it reads in a message ("95", "1360").
std::string format_number(double v);

}  // namespace ew::geometry
