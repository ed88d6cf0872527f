#include "simulate_shapes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <sstream>

#include "commands.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"
#include "morphcheck/organisms/shape_library.hpp"

namespace morphcheck::cli {

namespace {

// Trees of more robots are too many to be a useful set (7 robots: 7,752).
constexpr int kMaxRandomRobots = 6;

bool can_grow(const organisms::Tree& tree, model::Strategy strategy) {
  organisms::AnalysisOptions options;
  options.explain = false;
  const organisms::ShapeAnalysis a = organisms::analyse_shape(tree, options);
  if (!a.embeddable) return false;
  return strategy == model::Strategy::SingleEntry ? a.single_entry_open : a.multiple_entries_open;
}

// Bad names, files and sequences go to main's handlers, which print them as
// for every other command (exit 2).
organisms::Shape resolve_one(const std::string& word) { return organisms::resolve_shape(word); }

}  // namespace

std::size_t SimulateShapes::largest() const {
  std::size_t n = 0;
  for (const organisms::Shape& s : shapes) n = std::max(n, s.tree.size());
  return n;
}

SimulateShapes resolve_simulate_shapes(const std::string& argument, model::Strategy strategy) {
  SimulateShapes out;
  if (argument == "random") {
    for (const std::string& name : organisms::library_names()) {
      organisms::Shape s = *organisms::library_shape(name);
      if (can_grow(s.tree, strategy)) out.shapes.push_back(std::move(s));
    }
    out.random = true;
  } else if (argument.starts_with("random:")) {
    const std::string n_text = argument.substr(7);
    int n = 0;
    const auto [end, ec] = std::from_chars(n_text.data(), n_text.data() + n_text.size(), n);
    if (ec != std::errc{} || end != n_text.data() + n_text.size() || n < 2 || n > kMaxRandomRobots) {
      throw InputError(fmt::format("--shape {}: N must be a whole number from 2 to {}", argument, kMaxRandomRobots));
    }
    for (int robots = 2; robots <= n; ++robots) {
      organisms::for_each_sequence(static_cast<std::size_t>(robots), [&](std::string_view seq) {
        organisms::Tree t = organisms::parse_sequence(seq);
        if (can_grow(t, strategy)) out.shapes.push_back({std::string(seq), std::move(t), "", "sequence", ""});
        return true;
      });
    }
    out.random = true;
  } else if (argument.find(',') != std::string::npos) {
    std::stringstream in(argument);
    std::string word;
    while (std::getline(in, word, ',')) {
      if (word.empty()) throw InputError(fmt::format("--shape {}: an empty name in the list", argument));
      organisms::Shape s = resolve_one(word);
      if (!can_grow(s.tree, strategy)) {
        throw InputError(fmt::format("--shape: {} cannot be grown by {} entries (see morphcheck shape {})", s.name,
                                     model::to_string(strategy), word));
      }
      out.shapes.push_back(std::move(s));
    }
    out.random = true;
  } else {
    out.shapes.push_back(resolve_one(argument));
  }
  if (out.shapes.empty()) throw InputError(fmt::format("--shape {}: no shape in the set can be grown", argument));
  return out;
}

}  // namespace morphcheck::cli
