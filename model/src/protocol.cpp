#include "morphcheck/model/protocol.hpp"

#include <array>
#include <utility>

namespace morphcheck::model {

namespace {

constexpr std::array<std::pair<Variant, std::string_view>, 2> kVariants{{
    {Variant::Paper, "paper"},
    {Variant::Hardened, "hardened"},
}};

constexpr std::array<std::pair<Mutation, std::string_view>, 8> kMutations{{
    {Mutation::None, "none"},
    {Mutation::BeaconStaysOn, "beacon-stays-on"},
    {Mutation::WrongBranch, "wrong-branch"},
    {Mutation::IdOffByOne, "id-off-by-one"},
    {Mutation::MissingTurnGuard, "missing-turn-guard"},
    {Mutation::LockOnInRange, "lock-on-in-range"},
    {Mutation::DeafWhilePaused, "deaf-while-paused"},
    {Mutation::BeaconOffOnPause, "beacon-off-on-pause"},
}};

template <class E, std::size_t N>
std::optional<E> lookup(const std::array<std::pair<E, std::string_view>, N>& table, std::string_view word) {
  for (const auto& [value, name] : table) {
    if (name == word) return value;
  }
  return std::nullopt;
}

template <class E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& table, E value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return "?";
}

}  // namespace

std::string_view to_string(Strategy s) { return s == Strategy::SingleEntry ? "single" : "multiple"; }
std::string_view to_string(Variant v) { return name_of(kVariants, v); }
std::string_view to_string(Mutation m) { return name_of(kMutations, m); }

std::optional<Strategy> parse_strategy(std::string_view word) {
  if (word == "single") return Strategy::SingleEntry;
  if (word == "multiple") return Strategy::MultipleEntries;
  return std::nullopt;
}
std::optional<Variant> parse_variant(std::string_view word) { return lookup(kVariants, word); }
std::optional<Mutation> parse_mutation(std::string_view word) { return lookup(kMutations, word); }

std::vector<std::string> variant_names() {
  std::vector<std::string> out;
  for (const auto& [v, name] : kVariants) out.emplace_back(name);
  return out;
}

std::vector<std::string> mutation_names() {
  std::vector<std::string> out;
  for (const auto& [m, name] : kMutations) out.emplace_back(name);
  return out;
}

}  // namespace morphcheck::model
