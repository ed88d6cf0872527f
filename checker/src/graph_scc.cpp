#include "graph_scc.hpp"

#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/property_map/property_map.hpp>

namespace morphcheck::checker::detail {

namespace {

struct KeepVertex {
  const std::vector<std::uint8_t>* keep = nullptr;
  bool operator()(VertexId v) const { return (*keep)[v] != 0; }
};

struct KeepEdge {
  const CsrGraph* graph = nullptr;
  const std::vector<std::uint8_t>* keep = nullptr;
  const std::vector<std::uint8_t>* cut = nullptr;
  bool operator()(const boost::graph_traits<CsrGraph>::edge_descriptor& e) const {
    const VertexId s = boost::source(e, *graph);
    if (!cut->empty() && (*cut)[s] != 0) return false;
    return (*keep)[s] != 0 && (*keep)[boost::target(e, *graph)] != 0;
  }
};

}  // namespace

std::vector<std::vector<VertexId>> components(const ExploredGraph& g, const std::vector<std::uint8_t>& keep,
                                              const std::vector<std::uint8_t>& cut, std::vector<VertexId>& comp) {
  using Filtered = boost::filtered_graph<CsrGraph, KeepEdge, KeepVertex>;
  const Filtered view(g.graph, KeepEdge{&g.graph, &keep, &cut}, KeepVertex{&keep});
  comp.assign(g.size(), kNoVertex);
  const auto map = boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, g.graph));
  const auto count = boost::strong_components(view, map);
  std::vector<std::vector<VertexId>> members(count);
  for (VertexId v = 0; v < g.size(); ++v) {
    if (keep[v] != 0) members[comp[v]].push_back(v);
  }
  return members;
}

bool has_internal_edge(const ExploredGraph& g, const std::vector<VertexId>& members, const std::vector<VertexId>& comp,
                       const std::vector<std::uint8_t>& cut) {
  for (VertexId u : members) {
    if (!cut.empty() && cut[u] != 0) continue;
    for (const auto& e : boost::make_iterator_range(boost::out_edges(u, g.graph))) {
      if (comp[boost::target(e, g.graph)] == comp[u]) return true;
    }
  }
  return false;
}

}  // namespace morphcheck::checker::detail
