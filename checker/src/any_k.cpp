#include "morphcheck/checker/any_k.hpp"

#include <algorithm>
#include <bit>
#include <chrono>

#include "morphcheck/checker/bfs.hpp"

namespace morphcheck::checker {

std::string_view to_string(AnyKVerdict v) {
  switch (v) {
    case AnyKVerdict::Holds: return "holds";
    case AnyKVerdict::Violated: return "violated";
    case AnyKVerdict::Inconclusive: return "inconclusive";
    case AnyKVerdict::Incomplete: return "incomplete";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

const PropertyOutcome* outcome_of(const CheckResult& r, int property) {
  for (const auto& o : r.outcomes) {
    if (o.property == property) return &o;
  }
  return nullptr;
}

}  // namespace

AnyKResult check_any_k(const model::Instance& base, const CheckDef& def, const AnyKDef& any) {
  AnyKResult out;
  out.cap = any.cap;
  out.max_k = any.max_k > 0 ? any.max_k : std::min(any.cap + 1, model::kMaxFreeRobots);
  const auto start = Clock::now();
  // One time budget for every run; an exhausted one stops a run at its first chunk.
  auto def_now = [&] {
    CheckDef d = def;
    if (def.time_limit_seconds > 0) {
      const double used = std::chrono::duration<double>(Clock::now() - start).count();
      d.time_limit_seconds = std::max(def.time_limit_seconds - used, 1e-9);
    }
    return d;
  };
  auto run_concrete = [&](int k) -> const ConcreteRun& {
    auto run = std::make_unique<ConcreteRun>();
    run->k = k;
    run->model = std::make_unique<model::AbstractModel>(model::with_free_robots(base, k));
    run->system = std::make_unique<ProtocolSystem>(*run->model);
    run->result = breadth_first_search(*run->system, def_now());
    out.concrete.push_back(std::move(run));
    return *out.concrete.back();
  };

  model::Instance capped = base;
  capped.free_cap = any.cap;
  out.capped_model = std::make_unique<model::AbstractModel>(capped);
  out.capped_system = std::make_unique<ProtocolSystem>(*out.capped_model);

  // K below the cap: the ordinary engine, exactly.
  for (int k = 1; k < any.cap; ++k) run_concrete(k);
  out.capped = breadth_first_search(*out.capped_system, def_now());

  for (PropertyMask m = def.properties & out.capped_system->properties(); m; m &= m - 1) {
    const int p = std::countr_zero(m);
    const PropertyOutcome* co = outcome_of(out.capped, p);
    if (!co) continue;
    AnyKOutcome o;
    o.property = p;
    o.capped = co->verdict;
    out.outcomes.push_back(o);
  }

  // A concrete run decides its K for a property: violated there, or not.
  auto record = [&](AnyKOutcome& o, const ConcreteRun& run) {
    o.k_tried.push_back(run.k);
    const PropertyOutcome* po = outcome_of(run.result, o.property);
    if (po && po->verdict == Verdict::Violated) {
      o.verdict = AnyKVerdict::Violated;
      o.k = run.k;
      o.witness = &run;
    } else if (!po || po->verdict != Verdict::Holds) {
      o.k_incomplete.push_back(run.k);
    }
  };
  for (AnyKOutcome& o : out.outcomes) {
    for (const auto& run : out.concrete) {
      if (o.verdict == AnyKVerdict::Violated) break;
      record(o, *run);
    }
  }
  // Violations of the capped model: checked again at concrete K >= cap.
  auto pending = [&] {
    return std::any_of(out.outcomes.begin(), out.outcomes.end(), [](const AnyKOutcome& o) {
      return o.verdict != AnyKVerdict::Violated && o.capped == Verdict::Violated;
    });
  };
  for (int k = any.cap; k <= out.max_k && pending(); ++k) {
    const ConcreteRun& run = run_concrete(k);
    for (AnyKOutcome& o : out.outcomes) {
      if (o.verdict != AnyKVerdict::Violated && o.capped == Verdict::Violated) record(o, run);
    }
  }
  for (AnyKOutcome& o : out.outcomes) {
    if (o.verdict == AnyKVerdict::Violated) continue;
    if (o.capped == Verdict::Violated) {
      o.verdict = AnyKVerdict::Inconclusive;
    } else if (o.capped == Verdict::Holds && o.k_incomplete.empty()) {
      o.verdict = AnyKVerdict::Holds;
    } else {
      o.verdict = AnyKVerdict::Incomplete;
    }
  }
  return out;
}

}  // namespace morphcheck::checker
