#include "morphcheck/organisms/shape_file.hpp"
#include "morphcheck/organisms/content_digest.hpp"
#include "morphcheck/organisms/text_escape.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <array>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace morphcheck::organisms {

namespace {


}  // namespace

ShapeFileError::ShapeFileError(std::string file, std::size_t line, std::size_t column, std::string message)
    : std::runtime_error(line == 0 ? fmt::format("{}: error: {}", escape_text(file), escape_text(message))
                                   : fmt::format("{}:{}:{}: error: {}", escape_text(file), line, column, escape_text(message))),
      file_(std::move(file)), line_(line), column_(column), message_(escape_text(message)) {}

namespace {

// Shape files are a few hundred bytes; this only keeps /dev/zero-like
// inputs from eating the memory.
constexpr std::size_t kMaxShapeFileBytes = std::size_t{16} << 20;

constexpr std::array<std::string_view, 4> kKeys{"name", "sequence", "names", "source"};

bool is_space(char c) { return c == ' ' || c == '\t'; }

bool valid_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
         c == '.';
}

// A value and the 1-based column where it starts on its line.
struct Field {
  std::string value;
  std::size_t line = 0;
  std::size_t column = 0;
};

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, std::size_t max_robots)
      : text_(text), file_(file), max_robots_(max_robots) {}

  Shape parse() {
    check_utf8();
    std::size_t line_no = 0;
    bool header_seen = false;
    std::size_t pos = 0;
    while (pos <= text_.size()) {
      std::size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      // The empty piece after a final newline is not a line of its own.
      if (pos == text_.size() && header_seen) break;
      std::string_view line = text_.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_no;
      last_line_ = line_no;
      if (!header_seen) {
        header(line, line_no);
        header_seen = true;
      } else {
        entry(line, line_no);
      }
      if (end == text_.size()) break;
      pos = end + 1;
    }
    return build();
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& message) const {
    throw ShapeFileError(std::string(file_), line, column, message);
  }

  // The text is UTF-8 (docs/shape-format.md): a shape's source line ends
  // up in JSON, which holds nothing else.
  void check_utf8() const {
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < text_.size();) {
      const std::size_t n = utf8_sequence_length(text_, i);
      if (n == 0) {
        fail(line, column, fmt::format("the text is not UTF-8: byte 0x{:02x}",
                                       static_cast<unsigned char>(text_[i])));
      }
      // Text is printed back (source:, names): no byte in it may drive a
      // terminal. A CR is allowed only as part of a CRLF line break.
      const auto c = static_cast<unsigned char>(text_[i]);
      const bool line_break = c == '\n' || (c == '\r' && (i + 1 == text_.size() || text_[i + 1] == '\n'));
      if ((c < 0x20 && c != '\t' && !line_break) || c == 0x7F) {
        fail(line, column, fmt::format("control byte 0x{:02x}: only tabs and line breaks may appear in a shape file", c));
      }
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        column += n;  // columns count bytes, as everywhere in this file
      }
      i += n;
    }
  }

  // The first line must name the format and its version, so a future
  // version can change anything below it.
  void header(std::string_view line, std::size_t line_no) {
    const std::string expected = fmt::format("{} {}", kShapeFormatMagic, kShapeFormatVersion);
    if (line.substr(0, kShapeFormatMagic.size()) != kShapeFormatMagic) {
      fail(line_no, 1, fmt::format("expected '{}' on the first line", expected));
    }
    std::size_t i = kShapeFormatMagic.size();
    if (i >= line.size() || !is_space(line[i])) fail(line_no, i + 1, "expected a space and the format version");
    while (i < line.size() && is_space(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    const std::string_view version = line.substr(i, j - i);
    if (version.empty()) fail(line_no, i + 1, "expected the format version");
    if (version != std::to_string(kShapeFormatVersion)) {
      fail(line_no, i + 1, fmt::format("unsupported format version '{}': this morphcheck reads version {}", version,
                                       kShapeFormatVersion));
    }
    for (std::size_t k = j; k < line.size(); ++k) {
      if (!is_space(line[k])) fail(line_no, k + 1, "unexpected text after the format version");
    }
  }

  void entry(std::string_view line, std::size_t line_no) {
    std::size_t i = 0;
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size() || line[i] == '#') return;  // blank or comment
    const std::size_t colon = line.find(':', i);
    std::size_t key_end = i;
    while (key_end < line.size() && line[key_end] != ':' && !is_space(line[key_end])) ++key_end;
    const std::string key(line.substr(i, key_end - i));
    if (colon == std::string_view::npos) fail(line_no, i + 1, fmt::format("expected 'key: value', got no ':'"));
    if (key_end != colon) fail(line_no, key_end + 1, "expected ':' right after the key");
    bool known = false;
    for (std::string_view k : kKeys) known = known || k == key;
    if (!known) {
      fail(line_no, i + 1, fmt::format("unknown key '{}': expected name, sequence, names or source", key));
    }
    std::size_t v = colon + 1;
    while (v < line.size() && is_space(line[v])) ++v;
    std::size_t v_end = line.size();
    while (v_end > v && is_space(line[v_end - 1])) --v_end;
    Field field{std::string(line.substr(v, v_end - v)), line_no, v + 1};
    if (key == "source") {  // may span several lines
      source_ += source_.empty() ? field.value : "\n" + field.value;
      return;
    }
    const auto [it, inserted] = fields_.emplace(key, field);
    if (!inserted) {
      fail(line_no, i + 1, fmt::format("duplicate key '{}' (first given on line {})", key, it->second.line));
    }
  }

  // A missing key is reported at the last line, where it could have been.
  const Field& required(const std::string& key) const {
    const auto it = fields_.find(key);
    if (it == fields_.end()) fail(last_line_, 1, fmt::format("missing '{}:' line", key));
    return it->second;
  }

  Shape build() const {
    Shape shape;
    const Field& name = required("name");
    if (name.value.empty()) fail(name.line, name.column, "expected a shape name after 'name:'");
    for (std::size_t k = 0; k < name.value.size(); ++k) {
      if (!valid_name_char(name.value[k])) {
        fail(name.line, name.column + k, "a shape name may contain only letters, digits, '-', '_' and '.'");
      }
    }
    shape.name = name.value;
    const Field& sequence = required("sequence");
    try {
      shape.tree = parse_sequence(sequence.value, max_robots_);
    } catch (const ParseError& e) {
      fail(sequence.line, sequence.column + e.column() - 1, fmt::format("in the sequence: {}", e.what()));
    }
    if (const auto it = fields_.find("names"); it != fields_.end()) names(it->second, shape.tree);
    shape.source = source_;
    shape.origin = std::string(file_);
    return shape;
  }

  // Node names in pre-order, separated by white space.
  void names(const Field& field, Tree& tree) const {
    std::vector<std::string> names;
    std::map<std::string, std::size_t> column_of;
    const std::string& v = field.value;
    for (std::size_t i = 0; i < v.size();) {
      if (is_space(v[i])) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < v.size() && !is_space(v[j])) ++j;
      std::string token = v.substr(i, j - i);
      for (std::size_t k = 0; k < token.size(); ++k) {
        if (!valid_name_char(token[k])) {
          fail(field.line, field.column + i + k, "a node name may contain only letters, digits, '-', '_' and '.'");
        }
      }
      if (const auto it = column_of.find(token); it != column_of.end()) {
        fail(field.line, field.column + i,
             fmt::format("node name '{}' appears twice (first at column {})", token, it->second));
      }
      column_of.emplace(token, field.column + i);
      names.push_back(std::move(token));
      i = j;
    }
    if (names.size() != tree.size()) {
      fail(field.line, field.column,
           fmt::format("expected {} node names (one per robot, in pre-order), got {}", tree.size(), names.size()));
    }
    tree.set_names(names);
  }

  std::string_view text_;
  std::string_view file_;
  std::size_t max_robots_;
  std::map<std::string, Field> fields_;
  std::string source_;
  std::size_t last_line_ = 0;
};

}  // namespace

Shape parse_shape_text(std::string_view text, std::string_view file, std::size_t max_robots) {
  return Parser(text, file, max_robots).parse();
}

Shape read_shape_file(const std::filesystem::path& path, std::size_t max_robots) {
  // Only a regular file, and only so much of it: /dev/zero or a FIFO would
  // never end, and a directory is no shape.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw ShapeFileError(path.string(), 0, 0, "cannot open the file");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool dir = S_ISDIR(st.st_mode);
    ::close(fd);
    throw ShapeFileError(path.string(), 0, 0, dir ? "cannot read the file: it is a directory"
                                                  : "cannot read the file: not a regular file");
  }
  std::string text;
  std::array<char, 65536> buffer{};
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      if (n < 0) throw ShapeFileError(path.string(), 0, 0, "cannot read the file");
      break;
    }
    if (text.size() + static_cast<std::size_t>(n) > kMaxShapeFileBytes) {
      ::close(fd);
      throw ShapeFileError(path.string(), 0, 0,
                           fmt::format("cannot read the file: larger than {} MiB", kMaxShapeFileBytes >> 20));
    }
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
  Shape shape = parse_shape_text(text, path.string(), max_robots);
  shape.digest = sha256_hex(text);
  return shape;
}

std::string format_shape_text(const Shape& shape) {
  std::string out = fmt::format("{} {}\n", kShapeFormatMagic, kShapeFormatVersion);
  out += fmt::format("name: {}\n", shape.name);
  out += fmt::format("sequence: {}\n", shape.tree.sequence());
  if (shape.tree.has_names()) {
    out += "names:";
    for (NodeId id = 0; id < shape.tree.size(); ++id) out += " " + shape.tree.display_name(id);
    out += '\n';
  }
  std::istringstream source(shape.source);
  for (std::string line; std::getline(source, line);) out += fmt::format("source: {}\n", line);
  return out;
}

}  // namespace morphcheck::organisms
