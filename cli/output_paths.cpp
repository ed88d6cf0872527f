#include "output_paths.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <filesystem>
#include <optional>

#include "commands.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

/// How a path is compared: an existing file by what it is, a new one by its name.
struct Identity {
  bool exists = false;
  bool regular = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string name;
  bool operator==(const Identity& o) const {
    return exists == o.exists && (exists ? dev == o.dev && ino == o.ino : name == o.name);
  }
};

std::optional<Identity> identity(const std::string& path) {
  if (path.empty() || path == "-") return std::nullopt;
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.regular = S_ISREG(st.st_mode);
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    if (!id.regular) return std::nullopt;
    return id;
  }
  std::error_code error;
  id.name = std::filesystem::weakly_canonical(std::filesystem::absolute(path, error), error).lexically_normal().string();
  return id;
}

}  // namespace

void refuse_overlapping_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  std::vector<std::pair<const NamedPath*, Identity>> seen;
  for (const NamedPath& in : inputs) {
    if (const auto id = identity(in.path)) seen.emplace_back(&in, *id);
  }
  const std::size_t input_count = seen.size();
  for (const NamedPath& out : outputs) {
    const auto id = identity(out.path);
    if (!id) continue;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (!(seen[i].second == *id)) continue;
      const NamedPath& other = *seen[i].first;
      const std::string what = i < input_count ? fmt::format("is the input {} '{}': writing it would destroy it", other.option,
                                                             escape_text(other.path))
                                               : fmt::format("is the same file as {} '{}': one would overwrite the other",
                                                             other.option, escape_text(other.path));
      throw InputError(fmt::format("{} '{}' {}", out.option, escape_text(out.path), what));
    }
    seen.emplace_back(&out, *id);
  }
}

}  // namespace morphcheck::cli
