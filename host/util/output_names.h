// Names for per-input output files (conform's NAME.gpu.png, NAME.cpu.png,
// NAME.diff.png) that stay distinct when inputs share a file name.
#pragma once

#include <string>
#include <vector>

namespace smoothrt {

// One name per input, in order: the file's stem ("x" for "ca/x.json"); where
// several inputs share a stem, each of them is prefixed with its folder's name
// ("ca_x", "cb_x"); a name that is still taken by an earlier input gets "-2",
// "-3", ... (the first keeps it). Deterministic: it depends on the inputs'
// paths and order only.
std::vector<std::string> distinct_output_names(const std::vector<std::string>& inputs);

}  // namespace smoothrt
