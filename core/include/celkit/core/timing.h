#pragma once
// Timing charts (README.md, "File formats"): where the inbetweens fall between two keys.
#include <string_view>
#include <vector>

namespace celkit {

// Parses a timing chart into increasing t values, each strictly inside (0, 1):
//   "0.25,0.5,0.75"  the listed values (sorted, duplicates removed);
//   "even:N"         N inbetweens evenly spaced, t_i = i / (N + 1);
//   "slow-in-out:N"  N inbetweens eased out of key A and into key B (the animator's slow in and
//                    slow out): t_i = (1 - cos(pi i / (N + 1))) / 2, denser near the keys.
// Throws InputError naming the chart for anything else, or a t outside (0, 1), or N < 1.
std::vector<double> parse_timing(std::string_view chart);

}  // namespace celkit
