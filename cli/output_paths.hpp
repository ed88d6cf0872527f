#pragma once
// An output must never overwrite an input or another output of the same
// run: `export --map` equal to `--promela` would replace the model with its
// map, and `--junit` equal to `--shapes` the list being swept.

#include <string>
#include <utility>
#include <vector>

namespace morphcheck::cli {

/// A file named on the command line, with the option that named it.
struct NamedPath {
  std::string option;  // e.g. "--junit" or "SHAPE"
  std::string path;
};

/// Throws InputError when an output is the same file as an input or as
/// another output (by device and inode where the file exists, else by its
/// absolute, normalised path). Empty paths and "-" (stdout) are skipped,
/// as is a target that is not a regular file (/dev/null twice is fine).
void refuse_overlapping_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace morphcheck::cli
