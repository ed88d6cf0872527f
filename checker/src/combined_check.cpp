// The combined engine (combined.hpp): the explicit search at K on the
// calling thread, the Z3 proof for every K on a thread of its own, each
// told what the other has decided through two masks.

#include "morphcheck/checker/combined.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"

namespace morphcheck::checker {

std::vector<CombinedOutcome> merge_verdicts(const CheckResult& search, PropertyMask proved_for_every_k) {
  std::vector<CombinedOutcome> out;
  for (const PropertyOutcome& s : search.outcomes) {
    CombinedOutcome o;
    o.property = s.property;
    o.proved_for_every_k = ((proved_for_every_k >> s.property) & 1u) != 0;
    o.searched_to_the_end = search.exhausted;
    if (s.verdict == Verdict::Violated) {
      // A counterexample at this K is a run of this very model: it wins, and
      // a proof that says otherwise is a bug in one of the two encodings.
      o.verdict = Verdict::Violated;
      o.disagreement = o.proved_for_every_k;
    } else if (s.verdict == Verdict::Holds || o.proved_for_every_k) {
      o.verdict = Verdict::Holds;
    } else {
      o.verdict = Verdict::Incomplete;
    }
    out.push_back(o);
  }
  return out;
}

CombinedResult combined_check(const model::AbstractModel& m, const CombinedDef& def) {
  // An instance Z3 does not encode is refused before anything runs
  // (SymbolicUnsupported), not after the search has spent its time.
  { const SymbolicModel encodable(m); }
  const auto start = std::chrono::steady_clock::now();
  const ProtocolSystem system(m);
  std::atomic<PropertyMask> proved{0};     // by Z3, for every K
  std::atomic<PropertyMask> violated{0};   // by the search, at this K
  std::atomic<bool> stop_proof{false};
  std::atomic<bool> proof_done{false};

  SymbolicDef proof = def.proof;
  proof.properties = def.search.properties;
  proof.counterexamples = false;
  proof.decided_elsewhere = &violated;
  proof.proved_out = &proved;
  proof.stop = &stop_proof;
  CombinedResult out;
  std::exception_ptr proof_error;
  std::thread prover([&] {
    try {
      out.proof = symbolic_check(m, proof);
    } catch (...) {
      // Z3 stopped from here may throw ("canceled") outside a query instead
      // of answering unknown; its published proofs stand, since each was
      // complete when published. Any other failure is the run's.
      if (!stop_proof.load()) proof_error = std::current_exception();
    }
    proof_done = true;
  });
  struct JoinOnExit {
    std::thread& t;
    std::atomic<bool>& stop;
    ~JoinOnExit() {
      stop = true;
      if (t.joinable()) t.join();
    }
  } join{prover, stop_proof};

  CheckDef search = def.search;
  // Z3 works on one core: by default the search takes the others.
  if (search.threads == 0) search.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
  search.settled_elsewhere = &proved;
  // The search is a hedge once its counterexamples are found, and Z3 ends
  // it: their traces are rebuilt while Z3 still works, not after.
  search.traces_as_found = true;
  search.violations_found = &violated;
  out.result = breadth_first_search(system, search);  // its violations are in `violated` by now

  // Z3 is still needed only where the search left a property open; the
  // run's time limit and an interrupt end it too.
  const PropertyMask wanted = def.search.properties & system.properties();
  if (out.result.exhausted || ((violated.load() | proved.load()) & wanted) == wanted) stop_proof = true;
  // Only a finished search decides a holds without Z3: only then was Z3 cut
  // short of something it might have proved.
  out.proof_stopped_by_search = out.result.exhausted && !proof_done.load();
  const double limit = def.search.time_limit_seconds;
  while (!proof_done.load()) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if ((def.search.stop != nullptr && def.search.stop->load()) || (limit > 0 && seconds >= limit)) stop_proof = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  prover.join();
  if (proof_error) std::rethrow_exception(proof_error);

  // The published proofs, not Z3's result: a run stopped early may have
  // thrown before it assembled one.
  out.outcomes = merge_verdicts(out.result, proved.load());
  bool open = false;
  for (std::size_t i = 0; i < out.outcomes.size(); ++i) {
    out.result.outcomes[i].verdict = out.outcomes[i].verdict;
    open = open || out.outcomes[i].verdict == Verdict::Incomplete;
  }
  // The search's reason stands for what is still open; a search that
  // stopped because Z3 had settled the rest left nothing open.
  if (!open) out.result.incomplete_reason.clear();
  return out;
}

}  // namespace morphcheck::checker
