// Agreement of the Z3 engine with the explicit engine (docs/z3-engine.md,
// "Why a proof holds for all K"): for shapes of up to 4 robots, both strategies, both worlds,
// with and without IR loss, paper and hardened, the explicit search at
// K = 1, 2, 3 and Z3's BMC at the same K give the same verdict for every
// safety property and the same shortest counterexample length; a property
// Spacer proves for all K holds at K = 1, 2, 3.
//
// ctest runs a sample drawn with a fixed seed. The whole matrix (71 shapes x
// 16 configurations) runs with MORPHCHECK_Z3_AGREEMENT=full, a slice with
// robots:N (shapes of at most N robots) or shapes:B0,BB00 (those shapes; an
// entry may narrow its shape's configurations by their fields in order,
// B0L0R0/multiple/hardened):
//   MORPHCHECK_Z3_AGREEMENT=full build/default/tests/checker/symbolic_test --gtest_filter='SymbolicAgreement.Sample*'
// printing one line per configuration.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/checker/symbolic.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/sequence.hpp"

namespace morphcheck::checker {
namespace {

struct Config {
  std::string sequence;
  model::Strategy strategy;
  model::Variant variant;
  model::WorldKind world;
  bool ir_loss;
  bool jostle = false;  // the fault `jostle`: a competitor knocks a robot out of Docking
};

std::string faults_of(const Config& c) {
  if (c.ir_loss) return c.jostle ? "ir-loss,jostle" : "ir-loss";
  return c.jostle ? "jostle" : "none";
}

std::string name(const Config& c) {
  return fmt::format("{} {} {} {} {}", c.sequence, model::to_string(c.strategy), model::to_string(c.variant),
                     model::to_string(c.world), faults_of(c));
}

std::vector<Config> matrix() {
  std::vector<Config> out;
  for (std::size_t n = 1; n <= 4; ++n) {
    for (const std::string& seq : organisms::all_sequences(n)) {
      for (auto st : {model::Strategy::SingleEntry, model::Strategy::MultipleEntries}) {
        for (auto v : {model::Variant::Paper, model::Variant::Hardened}) {
          for (auto w : {model::WorldKind::Exclusive, model::WorldKind::Permissive}) {
            for (bool loss : {false, true}) out.push_back({seq, st, v, w, loss});
          }
        }
      }
    }
  }
  return out;
}

std::unique_ptr<model::AbstractModel> make_model(const Config& c, int k) {
  model::Instance inst;
  inst.target = organisms::parse_sequence(c.sequence);
  inst.protocol = {c.strategy, c.variant, model::Mutation::None};
  inst.free_robots = k;
  inst.faults = model::faults_for(inst.protocol, model::parse_faults(faults_of(c)));
  inst.world = c.world;
  return std::make_unique<model::AbstractModel>(std::move(inst));
}

/// Compares one configuration at K = 1, 2, 3; returns a description of the
/// first disagreement, or "".
std::string compare(const Config& c) {
  for (int k = 1; k <= 3; ++k) {
    std::unique_ptr<model::AbstractModel> m;
    try {
      m = make_model(c, k);
    } catch (const model::ModelError&) {
      return "";  // an instance neither engine takes
    }
    const ProtocolSystem sys(*m);
    CheckDef def;
    def.threads = 1;
    CheckResult explicit_result;
    try {
      explicit_result = breadth_first_search(sys, def);
    } catch (const std::exception&) {
      return "";  // a run the explicit model cannot represent (ModelLimitation)
    }
    if (!explicit_result.exhausted) return "";
    int depth = 6;
    for (const auto& o : explicit_result.outcomes) {
      if (o.verdict == Verdict::Violated) depth = std::max(depth, static_cast<int>(o.trace ? o.trace->length() : o.depth));
    }
    SymbolicDef sdef;
    sdef.depth = depth;
    const SymbolicResult z = symbolic_check(*m, sdef);
    for (std::size_t i = 0; i < explicit_result.outcomes.size(); ++i) {
      const PropertyOutcome& e = explicit_result.outcomes[i];
      const PropertyOutcome& s = z.result.outcomes[i];
      const std::string prop(properties::info(static_cast<properties::PropertyId>(e.property)).name);
      const std::size_t e_len = e.trace ? e.trace->length() : e.depth;
      if (e.verdict == Verdict::Violated) {
        const std::size_t s_len = s.trace ? s.trace->length() : s.depth;
        if (s.verdict != Verdict::Violated || s_len != e_len) {
          return fmt::format("{} K={} {}: explicit violated in {} steps, z3 {} ({})", name(c), k, prop, e_len,
                             to_string(s.verdict), s_len);
        }
      } else if (e.verdict == Verdict::Holds && s.verdict != Verdict::Bounded) {
        return fmt::format("{} K={} {}: explicit holds, z3 {}", name(c), k, prop, to_string(s.verdict));
      }
    }
  }
  return "";
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out(1);
  for (char ch : text) {
    if (ch == sep) {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

TEST(SymbolicAgreement, SampleOfTheMatrix) {
  const std::vector<Config> all = matrix();
  ASSERT_EQ(all.size(), 71u * 16u);
  std::mt19937 rng(20261213);
  // MORPHCHECK_Z3_AGREEMENT: "full" (every configuration), "robots:N"
  // (every shape of at most N robots), "shapes:SEQ,SEQ" (every
  // configuration of those sequences); unset: the sample.
  const std::string slice = std::getenv("MORPHCHECK_Z3_AGREEMENT") ? std::getenv("MORPHCHECK_Z3_AGREEMENT") : "";
  const bool full = !slice.empty();
  std::vector<Config> chosen;
  if (slice == "full") {
    chosen = all;
  } else if (slice.rfind("robots:", 0) == 0) {
    const std::size_t n = std::stoul(slice.substr(7));
    for (const Config& c : all) {
      if (organisms::parse_sequence(c.sequence).size() <= n) chosen.push_back(c);
    }
  } else if (slice.rfind("shapes:", 0) == 0) {
    const std::vector<std::string> entries = split(slice.substr(7), ',');
    std::vector<int> matched(entries.size(), 0);
    for (const Config& c : all) {
      const std::vector<std::string> fields = split(name(c), ' ');
      for (std::size_t e = 0; e < entries.size(); ++e) {
        const std::vector<std::string> want = split(entries[e], '/');
        bool match = want.size() <= fields.size();
        for (std::size_t i = 0; match && i < want.size(); ++i) match = want[i] == fields[i];
        if (match) {
          ++matched[e];
          chosen.push_back(c);
          break;
        }
      }
    }
    for (std::size_t e = 0; e < entries.size(); ++e) {
      EXPECT_GT(matched[e], 0) << "MORPHCHECK_Z3_AGREEMENT: '" << entries[e] << "' names no configuration of the matrix";
    }
  } else if (full) {
    FAIL() << "MORPHCHECK_Z3_AGREEMENT: expected full, robots:N or shapes:SEQ,SEQ, got '" << slice << "'";
  } else {
    // Eight since BMC runs on the finite-domain solver (about 20 s of CPU
    // for the eight); two before.
    for (int i = 0; i < 8; ++i) chosen.push_back(all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)]);
  }
  int compared = 0;
  for (const Config& c : chosen) {
    SCOPED_TRACE(name(c));
    const std::string why = compare(c);
    EXPECT_EQ(why, "");
    ++compared;
    if (full) {
      fmt::print("{} {}\n", name(c), why.empty() ? "agree" : why);
      std::fflush(stdout);  // a long slice shows its progress
    }
  }
  EXPECT_EQ(compared, static_cast<int>(chosen.size()));
}

TEST(SymbolicAgreement, TheSeedAloneAgrees) {
  // The matrix's 1-robot shape (the empty sequence: the seed alone, no
  // site) crashed the encoding, which indexed a per-site tally by the site
  // of codebook records for a site that does not exist. Both engines now
  // agree on it, all-K included.
  for (auto v : {model::Variant::Paper, model::Variant::Hardened}) {
    const Config c{"", model::Strategy::MultipleEntries, v, model::WorldKind::Exclusive, true};
    EXPECT_EQ(compare(c), "");
    const auto m = make_model(c, 1);
    const SymbolicResult z = symbolic_check(*m, SymbolicDef{});
    ASSERT_EQ(z.result.outcomes.size(), 6u);
    for (const auto& o : z.result.outcomes) EXPECT_EQ(o.verdict, Verdict::Holds) << o.property;
  }
}

TEST(SymbolicAgreement, AllKProofMeetsNoViolationAtSmallK) {
  // B0, single entry, hardened, permissive: Spacer proves every property for all K.
  const Config c{"B0", model::Strategy::SingleEntry, model::Variant::Hardened, model::WorldKind::Permissive, false};
  const auto m = make_model(c, 1);
  SymbolicDef def;
  def.properties = properties::bit(properties::PropertyId::NoDoubleDocking) | properties::bit(properties::PropertyId::NoDeadlock);
  const SymbolicResult z = symbolic_check(*m, def);
  ASSERT_TRUE(z.all_k);
  for (const auto& o : z.result.outcomes) EXPECT_EQ(o.verdict, Verdict::Holds) << o.property;
  for (int k = 1; k <= 3; ++k) {
    const auto mk = make_model(c, k);
    const ProtocolSystem sys(*mk);
    CheckDef cdef;
    cdef.properties = def.properties;
    const CheckResult r = breadth_first_search(sys, cdef);
    for (const auto& o : r.outcomes) EXPECT_EQ(o.verdict, Verdict::Holds) << "K=" << k << " property " << o.property;
  }
}

TEST(SymbolicAgreement, AllKRefutesWithAReplayedTrace) {
  // B0, multiple entries, paper, with the knock-out (`jostle`): a phantom
  // lock (lock-on-sender) from K = 2 on.
  const Config c{"B0", model::Strategy::MultipleEntries, model::Variant::Paper, model::WorldKind::Exclusive, false, true};
  const auto m = make_model(c, 1);
  SymbolicDef def;
  def.properties = properties::bit(properties::PropertyId::LockOnSender);
  const SymbolicResult z = symbolic_check(*m, def);
  ASSERT_EQ(z.result.outcomes.size(), 1u);
  EXPECT_EQ(z.result.outcomes[0].verdict, Verdict::Violated);
  ASSERT_TRUE(z.result.outcomes[0].trace);
  EXPECT_EQ(z.result.outcomes[0].trace->length(), 9u);  // the explicit engine's, K = 2 (docs/findings.md)
  EXPECT_TRUE(z.result.outcomes[0].trace->ends_with_violating_step);
  EXPECT_EQ(z.trace_k, 2);
}

TEST(SymbolicAgreement, AllKCounterexampleHasTheShortestLengthAtTheSmallestK) {
  // The rule: an all-K counterexample is a shortest one over every K
  // searched, and among the K with one of that length, the smallest. B0,
  // multiple entries, paper, `jostle`: lock-on-sender and no-deadlock, 9
  // steps from K = 2 on (K = 3 has 9-step ones too); K = 1 has none.
  const Config c{"B0", model::Strategy::MultipleEntries, model::Variant::Paper, model::WorldKind::Exclusive, false, true};
  const auto m = make_model(c, 1);
  SymbolicDef def;
  def.properties = properties::bit(properties::PropertyId::LockOnSender) | properties::bit(properties::PropertyId::NoDeadlock);
  const SymbolicResult z = symbolic_check(*m, def);
  ASSERT_EQ(z.result.outcomes.size(), 2u);
  EXPECT_EQ(z.trace_k, 2);
  for (const auto& o : z.result.outcomes) {
    EXPECT_EQ(o.verdict, Verdict::Violated) << o.property;
    ASSERT_TRUE(o.trace) << o.property;  // both at K = 2: both have the trace model's K
    EXPECT_EQ(o.trace->length(), 9u) << o.property;
  }
  EXPECT_EQ(z.z3.bmc_k_min, 1);
  EXPECT_EQ(z.z3.bmc_k_max, model::kMaxFreeRobots);
  EXPECT_EQ(z.z3.bmc_depth, 9);  // BMC stopped once both were found
  EXPECT_EQ(z.z3.bmc_found, 2);  // by the short search before Spacer
  EXPECT_EQ(z.z3.spacer_refuted, 0);
  // The K below has no counterexample of that length, and the K above has
  // one of the same length (so the smallest K was chosen, not the only one).
  for (const auto& [k, expect] : {std::pair{1, Verdict::Bounded}, std::pair{3, Verdict::Violated}}) {
    const auto mk = make_model(c, k);
    SymbolicDef bdef;
    bdef.properties = def.properties;
    bdef.depth = 9;
    const SymbolicResult b = symbolic_check(*mk, bdef);
    for (const auto& o : b.result.outcomes) {
      EXPECT_EQ(o.verdict, expect) << "K=" << k << " property " << o.property;
      if (expect == Verdict::Violated) {
        EXPECT_EQ(o.depth, 9u) << "K=" << k << " property " << o.property;
      }
    }
  }
}

TEST(SymbolicAgreement, StatisticsSayWhatZ3Did) {
  // No state count (Z3 stores none): the relation's size, Spacer's answers
  // and BMC's depth. B0, single entry, hardened, permissive: two proofs.
  const Config c{"B0", model::Strategy::SingleEntry, model::Variant::Hardened, model::WorldKind::Permissive, false};
  const auto m = make_model(c, 1);
  SymbolicDef def;
  def.properties = properties::bit(properties::PropertyId::ShapeCorrect) | properties::bit(properties::PropertyId::NoDeadlock);
  const SymbolicResult z = symbolic_check(*m, def);
  EXPECT_EQ(z.result.stats.states, 0u);
  EXPECT_TRUE(z.z3.invariant_inductive);
  EXPECT_GT(z.z3.invariant_facts, 0);
  EXPECT_LE(z.z3.invariant_facts, z.z3.invariant_candidates);
  EXPECT_EQ(z.z3.spacer_proved + z.z3.proved_by_invariant + z.z3.proved_by_induction + z.z3.proved_by_strengthening, 2);
  EXPECT_EQ(z.z3.spacer_refuted, 0);
  EXPECT_EQ(z.z3.spacer_unknown, 0);
  if (z.z3.spacer_proved > 0) {
    EXPECT_GT(z.z3.spacer_max_level, 0);
  }
  EXPECT_EQ(z.z3.bmc_depth, 0);  // nothing refuted: no BMC
  EXPECT_EQ(z.z3.bmc_k_max, 0);
  EXPECT_EQ(z.z3.variables, static_cast<int>(m->sites().size()) + m->free_codes() - 1 + 1);
  EXPECT_GT(z.z3.commands, 0);
}

}  // namespace
}  // namespace morphcheck::checker
