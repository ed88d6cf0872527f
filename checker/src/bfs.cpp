#include "morphcheck/checker/bfs.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "counterexample.hpp"
#include "memory_budget.hpp"
#include "worker_pool.hpp"
#include "morphcheck/checker/state_store.hpp"
#include "reduction.hpp"
#include "symmetry_search.hpp"

namespace morphcheck::checker {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::Holds: return "holds";
    case Verdict::Violated: return "violated";
    case Verdict::Incomplete: return "incomplete";
    case Verdict::Bounded: return "no violation up to depth";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kChunkStates = 512;
constexpr int kMaxProperties = 32;

/// The first violation of a property met in a chunk. Violations are ordered
/// by the frontier position of the state and then by the order of its
/// steps, which is the order a one-threaded search meets them in.
struct Hit {
  std::uint64_t key = ~std::uint64_t{0};  // frontier index * 2^20 + sub-order
  std::uint64_t index = 0;
  std::optional<std::uint64_t> step_label;
  std::vector<std::uint64_t> step_successor;
};

constexpr int kMaxThreads = 64;

/// The thread that inserts the states of shard j: each thread owns a run of
/// adjacent shards, so that the shards' counters and queues that sit side
/// by side in memory are written by one thread (owning every threads-th
/// shard made each insert write a cache line the other thread also wrote).
int shard_owner(int shard, int threads) { return shard * threads / StateStore::kShards; }

/// What a chunk's part is reserved for before the chunk is expanded: the
/// successors per state seen so far, shared by the parts, with an eighth more
/// (a vector doubling from empty copied each successor about twice and
/// wasted a quarter on average).
std::size_t part_reserve(std::size_t chunk_states, double successors_per_state, int threads) {
  const double expected = static_cast<double>(chunk_states) * successors_per_state / threads;
  return static_cast<std::size_t>(expected * 1.125) + 16;
}

/// One chunk's successors, split by the thread that will insert them (the
/// owner of their shard), each part in generation order.
struct ChunkOut {
  struct Part {
    std::vector<std::uint64_t> states;
    std::vector<std::uint64_t> hashes;
  };
  std::vector<Part> parts;
  std::array<Hit, kMaxProperties> hits;
  PropertyMask hit_mask = 0;
  std::size_t successors() const {
    std::size_t n = 0;
    for (const Part& p : parts) n += p.hashes.size();
    return n;
  }
  std::size_t bytes() const {
    std::size_t n = 0;
    for (const Part& p : parts) n += (p.states.capacity() + p.hashes.capacity()) * sizeof(std::uint64_t);
    return n;
  }
};

class ChunkVisitor final : public SuccessorVisitor {
 public:
  ChunkVisitor(ChunkOut& out, const StateStore& store, int threads, PropertyMask wanted)
      : out_(out), store_(store), words_(store.words()), threads_(threads), wanted_(wanted) {}
  void start(std::uint64_t index) { index_ = index; produced_ = 0; }
  std::uint64_t produced() const { return produced_; }
  void operator()(const std::uint64_t* s, std::uint64_t label, PropertyMask step_violations) override {
    const std::uint64_t h = store_.key_hash(s);
    ChunkOut::Part& part = out_.parts[static_cast<std::size_t>(shard_owner(StateStore::shard_of(h), threads_))];
    if (words_ == 1) {
      part.states.push_back(*s);
    } else {
      part.states.insert(part.states.end(), s, s + words_);
    }
    part.hashes.push_back(h);
    ++produced_;
    if (const PropertyMask fresh = step_violations & wanted_) note_hits(s, label, fresh);
  }

 private:
  // Out of line (violations are rare): kept in, it made the call operator
  // too big for the appends above to be inlined (twice the instructions).
  [[gnu::noinline]] void note_hits(const std::uint64_t* s, std::uint64_t label, PropertyMask fresh) {
    while (fresh) {
      const int p = std::countr_zero(fresh);
      fresh &= fresh - 1;
      const std::uint64_t key = (index_ << 20) | std::min<std::uint64_t>(produced_, (1u << 20) - 1);
      Hit& hit = out_.hits[static_cast<std::size_t>(p)];
      if (key < hit.key) {
        hit = Hit{key, index_, label, std::vector<std::uint64_t>(s, s + words_)};
        out_.hit_mask |= PropertyMask{1} << p;
      }
    }
  }

  ChunkOut& out_;
  const StateStore& store_;
  int words_;
  int threads_;
  PropertyMask wanted_;
  std::uint64_t index_ = 0;
  std::uint64_t produced_ = 0;
};

}  // namespace

CheckResult breadth_first_search(const TransitionSystem& system, const CheckDef& def) {
  // Symmetry reduction: the same search over the quotient (symmetry.cpp).
  if (def.symmetry != nullptr) return detail::search_quotient(system, def);
  const int words = system.words();
  const auto w = static_cast<std::size_t>(words);
  const int threads = std::min(kMaxThreads, def.threads > 0 ? def.threads
                                                             : std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  const PropertyMask wanted = def.properties & system.properties();
  const PropertyMask deadlock = system.deadlock_property() & wanted;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  auto stop_requested = [&] { return def.stop != nullptr && def.stop->load(std::memory_order_relaxed); };

  CheckResult result;
  result.stats.threads = threads;
  result.stats.state_words = words;
  result.stats.reduction = def.reduction;

  detail::MemoryBudget budget(def.max_memory_bytes);
  // The automatic layout changes to compact at 1 GiB of plain tables, or at a
  // quarter of a memory limit, so that the limit is met densely rather than
  // reached early.
  const std::size_t plain_bytes = def.plain_store_bytes != 0 ? def.plain_store_bytes
                                  : def.max_memory_bytes == 0
                                      ? StateStore::kDefaultPlainBytes
                                      : std::min(StateStore::kDefaultPlainBytes, def.max_memory_bytes / 4);
  StateStore store(words, def.store, word_bits_of(system), plain_bytes);
  budget.add(store.bytes());
  std::vector<std::uint64_t> frontier(w);
  system.initial_state(frontier.data());
  store.insert(StateStore::shard_of(store.key_hash(frontier.data())), store.key_hash(frontier.data()), frontier.data());

  std::vector<std::unique_ptr<Expander>> expanders;
  for (int t = 0; t < threads; ++t) expanders.push_back(system.make_expander());
  detail::WorkerPool pool(threads);

  PropertyMask violated = 0;
  std::array<detail::ViolationSite, kMaxProperties> where;
  // CheckDef::traces_as_found: counterexamples rebuilt at the level they were found.
  std::array<std::optional<Counterexample>, kMaxProperties> early_traces;
  std::uint64_t transitions = 0;
  std::uint32_t depth = 0;
  std::vector<ChunkOut> chunks;
  std::array<std::vector<std::uint64_t>, StateStore::kShards> next_by_shard;
  std::atomic<bool> abort{false};
  std::string abort_reason;
  std::mutex abort_mutex;
  auto stop = [&](std::string why) {
    std::lock_guard lock(abort_mutex);
    if (!abort.exchange(true)) abort_reason = std::move(why);
  };
  constexpr const char* kMemoryLimit = "memory limit reached";
  // The largest successor buffer a chunk has needed: what the next chunk is
  // assumed to need, with room for a vector doubling in flight.
  std::atomic<std::size_t> chunk_estimate{0};
  // Partial-order reduction: the proviso asks the store (levels 0..depth).
  const detail::StoreVisited visited(store);
  std::atomic<std::uint64_t> reduced_expansions{0};
  std::atomic<std::uint64_t> expansions{0};
  auto last_progress = Clock::now();

  auto settled_elsewhere = [&]() -> PropertyMask {
    return def.settled_elsewhere != nullptr ? def.settled_elsewhere->load() & wanted : 0;
  };
  // Every property violated here or settled by the other engine.
  auto all_decided = [&](PropertyMask violated_here) {
    return wanted != 0 && ((violated_here | settled_elsewhere()) & wanted) == wanted;
  };
  // Checked every chunk too, since the other engine may settle the rest in
  // the middle of a level (a deep one takes seconds): the level in progress
  // is then abandoned.
  std::atomic<bool> nothing_open{false};
  auto decided_everything = [&](PropertyMask violated_before) {
    if (def.settled_elsewhere == nullptr || !all_decided(violated_before)) return false;
    nothing_open = true;
    return true;
  };

  for (;;) {
    // What is still to decide at this level. A property another engine has
    // settled is still checked: a counterexample to it here is a
    // disagreement between the engines, which the caller reports.
    const PropertyMask open = wanted & ~violated;
    const std::size_t frontier_states = frontier.size() / w;
    const std::size_t nchunks = (frontier_states + kChunkStates - 1) / kChunkStates;
    if (chunks.size() < nchunks) chunks.resize(nchunks);
    // Successors per state so far, for reserving each chunk's parts (0 at
    // the first level: nothing known yet).
    const double successors_per_state =
        transitions == 0 ? 0.0 : static_cast<double>(transitions) / static_cast<double>(std::max<std::size_t>(1, store.size() - frontier_states));
    std::atomic<std::size_t> next_chunk{0};
    std::atomic<std::uint64_t> level_transitions{0};
    const std::size_t stored = store.size();

    // Expand the level, chunk by chunk, in any order across threads.
    pool.run([&](int t) {
      Expander& ex = *expanders[static_cast<std::size_t>(t)];
      for (;;) {
        const std::size_t c = next_chunk.fetch_add(1);
        if (c >= nchunks || abort.load(std::memory_order_relaxed) || nothing_open.load()) return;
        if (stop_requested()) { stop("interrupted"); return; }
        if (decided_everything(violated)) return;
        const std::size_t estimate = chunk_estimate.load() + chunk_estimate.load() / 2;
        if (!budget.reserve(estimate)) { stop(kMemoryLimit); return; }
        ChunkOut& out = chunks[c];
        out.parts.resize(static_cast<std::size_t>(threads));
        const std::size_t bytes_before = out.bytes();
        const std::size_t end = std::min(frontier_states, (c + 1) * kChunkStates);
        const std::size_t want = part_reserve(end - c * kChunkStates, successors_per_state, threads);
        for (auto& part : out.parts) {
          part.states.clear();
          part.hashes.clear();
          if (successors_per_state > 0 && part.hashes.capacity() < want) {
            part.states.reserve(want * w);
            part.hashes.reserve(want);
          }
        }
        out.hit_mask = 0;
        for (Hit& h : out.hits) h.key = ~std::uint64_t{0};
        ChunkVisitor visitor(out, store, threads, open);
        try {
          for (std::size_t i = c * kChunkStates; i < end; ++i) {
            visitor.start(i);
            const Expansion e = def.reduction ? ex.expand_reduced(&frontier[i * w], visitor, open, visited)
                                              : ex.expand(&frontier[i * w], visitor, open);
            if (e.reduced) reduced_expansions.fetch_add(1, std::memory_order_relaxed);
            PropertyMask bad = e.state_violations & open;
            if (visitor.produced() == 0 && !e.final) bad |= deadlock & open;
            while (bad) {
              const int p = std::countr_zero(bad);
              bad &= bad - 1;
              Hit& h = out.hits[static_cast<std::size_t>(p)];
              const std::uint64_t key = static_cast<std::uint64_t>(i) << 20;
              if (key < h.key) {
                h = Hit{key, i, std::nullopt, {}};
                out.hit_mask |= PropertyMask{1} << p;
              }
            }
          }
          expansions.fetch_add(end - c * kChunkStates, std::memory_order_relaxed);
        } catch (const std::exception& e) {
          budget.release(estimate);
          stop(e.what());
          return;
        }
        // Replace the estimate by what the chunk really holds now.
        const std::size_t grown = out.bytes() - std::min(out.bytes(), bytes_before);
        budget.release(estimate);
        budget.add(grown);
        for (std::size_t e = chunk_estimate.load(); grown > e && !chunk_estimate.compare_exchange_weak(e, grown);) {}
        if (budget.exhausted()) stop(kMemoryLimit);
        level_transitions += out.successors();
        if (def.time_limit_seconds > 0 && elapsed() > def.time_limit_seconds) {
          stop("time limit reached");
        }
        if (t == 0 && def.on_progress && Clock::now() - last_progress >= std::chrono::duration<double>(def.progress_interval_seconds)) {
          last_progress = Clock::now();
          Progress p{stored, transitions + level_transitions.load(), frontier_states - std::min(frontier_states, end),
                     depth, elapsed(), budget.used()};
          def.on_progress(p);
        }
      }
    });
    transitions += level_transitions.load();
    if (abort || nothing_open) break;

    // Collect this level's first violations, in frontier order.
    const PropertyMask violated_before = violated;
    for (int p = 0; p < kMaxProperties; ++p) {
      const PropertyMask b = PropertyMask{1} << p;
      if (!(open & b)) continue;
      const Hit* best = nullptr;
      for (std::size_t c = 0; c < nchunks; ++c) {
        if ((chunks[c].hit_mask & b) && (!best || chunks[c].hits[static_cast<std::size_t>(p)].key < best->key)) {
          best = &chunks[c].hits[static_cast<std::size_t>(p)];
        }
      }
      if (!best) continue;
      violated |= b;
      detail::ViolationSite& site = where[static_cast<std::size_t>(p)];
      site.depth = depth;
      site.state.assign(&frontier[best->index * w], &frontier[best->index * w] + w);
      site.step_label = best->step_label;
      site.step_successor = best->step_successor;
    }
    if (def.violations_found != nullptr) def.violations_found->fetch_or(violated);
    const bool decided = all_decided(violated);
    if (!decided && def.want_traces && def.traces_as_found && violated != violated_before) {
      // The search goes on: rebuild these counterexamples now, from levels
      // 0..depth as they are, rather than at the end (the same traces).
      std::vector<detail::ViolationSite> fresh;
      std::vector<int> fresh_property;
      for (PropertyMask m = violated & ~violated_before; m; m &= m - 1) {
        fresh_property.push_back(std::countr_zero(m));
        fresh.push_back(where[static_cast<std::size_t>(fresh_property.back())]);
      }
      auto traces = detail::rebuild_counterexamples(system, store, fresh, def.reduction);
      for (std::size_t i = 0; i < traces.size(); ++i) {
        early_traces[static_cast<std::size_t>(fresh_property[i])] = std::move(traces[i]);
      }
    }
    if (decided) break;

    // The level is expanded: its states are no longer needed, and freeing
    // them before the visited set grows lowers the peak.
    budget.release(frontier.capacity() * sizeof(std::uint64_t));
    std::vector<std::uint64_t>().swap(frontier);

    // Insert the successors. Thread t owns the shards j with
    // shard_owner(j) == t and reads its part of every chunk in order, so each shard sees its
    // states in the same order whatever the number of threads. Every table
    // growth and queue growth is accounted before it happens.
    pool.run([&](int t) {
      for (int j = 0; j < StateStore::kShards; ++j) {
        if (shard_owner(j, threads) == t) next_by_shard[static_cast<std::size_t>(j)].clear();
      }
      for (std::size_t c = 0; c < nchunks; ++c) {
        if (nothing_open.load() || decided_everything(violated)) return;
        const ChunkOut::Part& part = chunks[c].parts[static_cast<std::size_t>(t)];
        const std::size_t n = part.hashes.size();
        constexpr std::size_t kAhead = 8;
        for (std::size_t i = 0; i < n; ++i) {
          if (i + kAhead < n) {
            const std::uint64_t ahead = part.hashes[i + kAhead];
            store.prefetch(StateStore::shard_of(ahead), ahead, &part.states[(i + kAhead) * w]);
          }
          const std::uint64_t h = part.hashes[i];
          const int j = StateStore::shard_of(h);
          const std::uint64_t* s = &part.states[i * w];
          const std::size_t growth = store.growth_bytes(j);
          const std::size_t old_table = growth ? store.shard_bytes(j) : 0;
          if (growth && !budget.reserve(growth)) { stop(kMemoryLimit); return; }
          const bool fresh = store.insert(j, h, s);
          budget.release(old_table);
          if (fresh) {
            auto& out = next_by_shard[static_cast<std::size_t>(j)];
            if (out.size() + w > out.capacity()) {
              const std::size_t want = std::max<std::size_t>(out.capacity() * 2, 256 * w);
              if (!budget.reserve(want * sizeof(std::uint64_t))) { stop(kMemoryLimit); return; }
              budget.release(out.capacity() * sizeof(std::uint64_t));
              out.reserve(want);
            }
            if (w == 1) {
              out.push_back(*s);
            } else {
              out.insert(out.end(), s, s + w);
            }
          }
        }
      }
    });
    if (nothing_open) break;
    // The successor buffers of as many chunks as the next level has are kept
    // (their memory, still accounted, is what those chunks will fill again:
    // freeing and growing them anew for every level cost a page fault per
    // 4 KiB and a copy per doubling); the others are freed, so that their
    // memory goes back for the visited set rather than waiting for a level
    // as big.
    std::size_t next_words = 0;
    for (const auto& part : next_by_shard) next_words += part.size();
    const std::size_t next_chunks = abort ? 0 : (next_words / w + kChunkStates - 1) / kChunkStates;
    for (std::size_t c = next_chunks; c < nchunks; ++c) {
      budget.release(chunks[c].bytes());
      chunks[c].parts = {};
    }
    if (abort) break;
    if (!budget.reserve(next_words * sizeof(std::uint64_t))) { stop(kMemoryLimit); break; }
    frontier.reserve(next_words);
    for (auto& part : next_by_shard) {
      frontier.insert(frontier.end(), part.begin(), part.end());
      budget.release(part.capacity() * sizeof(std::uint64_t));
      std::vector<std::uint64_t>().swap(part);
    }
    budget.recalibrate();
    if (frontier.empty()) {
      result.exhausted = true;
      break;
    }
    ++depth;
    if (def.max_states && store.size() > def.max_states) { stop("state limit reached"); break; }
    if (budget.exhausted()) { stop(kMemoryLimit); break; }
    if (def.time_limit_seconds > 0 && elapsed() > def.time_limit_seconds) { stop("time limit reached"); break; }
    if (stop_requested()) { stop("interrupted"); break; }
  }

  result.incomplete_reason = abort ? abort_reason : std::string{};
  result.stats.states = store.size();
  result.stats.transitions = transitions;
  result.stats.reduced_expansions = reduced_expansions.load();
  result.stats.full_expansions = expansions.load() - reduced_expansions.load();
  result.stats.depth = depth;
  result.stats.bytes_per_state = static_cast<double>(store.bytes()) / static_cast<double>(std::max<std::size_t>(1, store.size()));
  result.stats.store = Stats::Store{store.key_bits(), store.compact_shards(), StateStore::kShards};
  result.stats.peak_memory_bytes = std::max(budget.peak(), store.bytes());

  std::vector<detail::ViolationSite> sites;
  std::vector<int> site_property;
  for (int p = 0; p < kMaxProperties; ++p) {
    const PropertyMask b = PropertyMask{1} << p;
    if (!(wanted & b)) continue;
    PropertyOutcome o;
    o.property = p;
    if (violated & b) {
      o.verdict = Verdict::Violated;
      o.depth = where[static_cast<std::size_t>(p)].depth;
      if (auto& early = early_traces[static_cast<std::size_t>(p)]) {
        o.trace = std::move(early);
      } else {
        sites.push_back(where[static_cast<std::size_t>(p)]);
        site_property.push_back(static_cast<int>(result.outcomes.size()));
      }
    } else {
      // Holds only when nothing is left unexplored.
      o.verdict = result.exhausted ? Verdict::Holds : Verdict::Incomplete;
    }
    result.outcomes.push_back(std::move(o));
  }
  if (def.want_traces && !sites.empty()) {
    auto traces = detail::rebuild_counterexamples(system, store, sites, def.reduction);
    for (std::size_t i = 0; i < traces.size(); ++i) {
      result.outcomes[static_cast<std::size_t>(site_property[i])].trace = std::move(traces[i]);
    }
  }
  result.stats.seconds = elapsed();
  return result;
}

}  // namespace morphcheck::checker
