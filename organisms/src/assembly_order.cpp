#include "morphcheck/organisms/assembly_order.hpp"

#include <fmt/format.h>
#include <z3++.h>

#include <algorithm>
#include <cstdint>

#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/text_escape.hpp"

namespace morphcheck::organisms {

std::optional<std::string> order_problem(const Tree& tree, const AssemblyOrder& order) {
  if (order.size() != tree.size()) {
    return fmt::format("the order names {} robots, the shape has {}", order.size(), tree.size());
  }
  std::vector<bool> placed(tree.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const NodeId id = order[i];
    if (id >= tree.size()) return fmt::format("node {} is not in the shape", id);
    if (placed[id]) return fmt::format("robot {} appears twice", tree.display_name(id));
    if (i == 0 && id != Tree::root()) return fmt::format("the seed {} must come first", tree.display_name(Tree::root()));
    if (i > 0 && !placed[tree.node(id).parent]) {
      return fmt::format("robot {} comes before its parent {}", tree.display_name(id), tree.display_name(tree.node(id).parent));
    }
    placed[id] = true;
  }
  return std::nullopt;
}

std::optional<NodeId> first_closed_site(const Layout& layout, const AssemblyOrder& order) {
  Occupancy occ = Occupancy::for_layout(layout);
  occ.occupy(layout.placement(Tree::root()).cell);
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (!occ.site_open(layout.site_of(order[i]))) return order[i];
    occ.occupy(layout.placement(order[i]).cell);
  }
  return std::nullopt;
}

namespace {

/// The site of `robot` is closed once every robot of `docked` (and the seed) is there.
bool closes(const Layout& layout, const std::vector<NodeId>& docked, NodeId robot) {
  Occupancy occ = Occupancy::for_layout(layout);
  occ.occupy(layout.placement(Tree::root()).cell);
  for (NodeId d : docked) occ.occupy(layout.placement(d).cell);
  return !occ.site_open(layout.site_of(robot));
}

}  // namespace

OrderSynthesis synthesize_order(const Tree& tree, const GridOptions& grid) {
  OrderSynthesis out;
  const Layout layout(tree, grid);
  out.embeddable = layout.embeddable();
  if (!out.embeddable) return out;
  const std::size_t n = tree.size();
  if (n == 1) {
    out.order = AssemblyOrder{Tree::root()};
    return out;
  }
  // One context and solver per thread, each shape in a push/pop scope:
  // setting up Z3's default solver costs more (~20 ms) than solving a small
  // shape, and its plain SMT core is all this needs.
  thread_local z3::context ctx;
  thread_local z3::solver solver(ctx, z3::solver::simple());
  solver.push();
  struct Pop {
    z3::solver& s;
    ~Pop() { s.pop(); }
  } const pop{solver};
  z3::expr_vector pos(ctx);
  for (std::size_t i = 0; i < n; ++i) pos.push_back(ctx.int_const(fmt::format("pos{}", i).c_str()));
  solver.add(pos[0] == 0);
  for (std::size_t i = 1; i < n; ++i) {
    solver.add(pos[static_cast<unsigned>(i)] < static_cast<int>(n));
    solver.add(pos[static_cast<unsigned>(tree.node(static_cast<NodeId>(i)).parent)] < pos[static_cast<unsigned>(i)]);
  }
  solver.add(z3::distinct(pos));
  for (;;) {
    ++out.rounds;
    if (solver.check() == z3::unsat) return out;
    const z3::model model = solver.get_model();
    AssemblyOrder order(n);
    for (std::size_t i = 0; i < n; ++i) {
      order[static_cast<std::size_t>(model.eval(pos[static_cast<unsigned>(i)], true).get_numeral_int())] = static_cast<NodeId>(i);
    }
    if (order_problem(tree, order)) throw std::logic_error("Z3 proposed an order that breaks its own constraints");
    const std::optional<NodeId> closed = first_closed_site(layout, order);
    if (!closed) {
      out.order = order;
      return out;
    }
    // The robots docked before it close its site; drop those not needed
    // (sites only close as robots arrive, so any order that docks this
    // smaller set first closes it too).
    std::vector<NodeId> docked(order.begin() + 1, std::find(order.begin(), order.end(), *closed));
    for (std::size_t k = docked.size(); k-- > 0;) {
      std::vector<NodeId> fewer = docked;
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(k));
      if (closes(layout, fewer, *closed)) docked = std::move(fewer);
    }
    z3::expr_vector before(ctx);
    for (NodeId d : docked) before.push_back(pos[d] < pos[*closed]);
    solver.add(before.empty() ? ctx.bool_val(false) : !z3::mk_and(before));
    ++out.lemmas;
  }
}

// --- order files ------------------------------------------------------------

OrderFileError::OrderFileError(const std::string& file, std::size_t line, std::size_t column, const std::string& message)
    // Escaped: the message quotes the file, which may hold control bytes.
    : std::runtime_error(escape_text(fmt::format("{}:{}:{}: error: {}", file, line, column, message))) {}

std::string order_file_text(const Tree& tree, const AssemblyOrder& order) {
  std::string names;
  for (NodeId id : order) names += (names.empty() ? "" : " ") + tree.display_name(id);
  return fmt::format("# The order in which robots join (each after its parent): morphcheck shape --synthesize-order\n"
                     "{} {}\nshape {}\norder {}\n",
                     kOrderFormat, kOrderVersion, tree.sequence(), names);
}

namespace {

struct Word {
  std::string_view text;
  std::size_t column = 0;  // 1-based
};

std::vector<Word> words_of(std::string_view line) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') { ++i; continue; }
    if (line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '#') ++i;
    out.push_back({line.substr(start, i - start), start + 1});
  }
  return out;
}

}  // namespace

AssemblyOrder parse_order_file(std::string_view text, const std::string& file, const Tree& tree) {
  enum class Expect { Header, Shape, Order, End } expect = Expect::Header;
  AssemblyOrder order;
  std::size_t line_no = 0;
  std::size_t last_line = 1;
  auto fail = [&](std::size_t column, const std::string& message) -> void {
    throw OrderFileError(file, line_no, column, message);
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    const std::vector<Word> w = words_of(line);
    if (w.empty()) continue;
    last_line = line_no;
    switch (expect) {
      case Expect::Header:
        if (w[0].text != kOrderFormat) fail(w[0].column, fmt::format("expected '{} {}' first", kOrderFormat, kOrderVersion));
        if (w.size() != 2) fail(w[0].column, fmt::format("expected '{} <version>'", kOrderFormat));
        if (w[1].text != std::to_string(kOrderVersion)) {
          fail(w[1].column, fmt::format("unsupported version '{}': expected {}", w[1].text, kOrderVersion));
        }
        expect = Expect::Shape;
        break;
      case Expect::Shape:
        if (w[0].text != "shape" || w.size() != 2) fail(w[0].column, "expected 'shape <sequence>'");
        if (w[1].text != tree.sequence()) {
          fail(w[1].column, fmt::format("the order is for shape '{}', not for the shape checked ('{}')", w[1].text, tree.sequence()));
        }
        expect = Expect::Order;
        break;
      case Expect::Order: {
        if (w[0].text != "order") fail(w[0].column, "expected 'order <robot> <robot> ...'");
        std::vector<bool> placed(tree.size(), false);
        for (std::size_t i = 1; i < w.size(); ++i) {
          const std::optional<NodeId> id = tree.find_by_name(w[i].text);
          if (!id) fail(w[i].column, fmt::format("unknown robot '{}': the shape has robots 0 to {} (or their names)", w[i].text, tree.size() - 1));
          if (placed[*id]) fail(w[i].column, fmt::format("robot {} appears twice", w[i].text));
          if (order.empty() && *id != Tree::root()) {
            fail(w[i].column, fmt::format("the seed {} must come first", tree.display_name(Tree::root())));
          }
          if (!order.empty() && !placed[tree.node(*id).parent]) {
            fail(w[i].column, fmt::format("robot {} comes before its parent {}", w[i].text, tree.display_name(tree.node(*id).parent)));
          }
          placed[*id] = true;
          order.push_back(*id);
        }
        if (order.size() != tree.size()) {
          const auto missing = std::find(placed.begin(), placed.end(), false) - placed.begin();
          fail(line.size() + 1, fmt::format("the order names {} of the shape's {} robots (robot {} is missing)", order.size(),
                                            tree.size(), tree.display_name(static_cast<NodeId>(missing))));
        }
        expect = Expect::End;
        break;
      }
      case Expect::End:
        fail(w[0].column, "unexpected text after the order");
    }
  }
  if (expect != Expect::End) {
    line_no = last_line;
    throw OrderFileError(file, line_no, 1,
                         expect == Expect::Header ? fmt::format("empty order file: expected '{} {}'", kOrderFormat, kOrderVersion)
                         : expect == Expect::Shape ? std::string("missing 'shape <sequence>' line")
                                                   : std::string("missing 'order <robot> ...' line"));
  }
  return order;
}

}  // namespace morphcheck::organisms
