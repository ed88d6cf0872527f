// `morphcheck sweep`: every shape up to N robots (or a list of shapes) over a
// matrix of configurations, in one process, cases spread over --jobs
// threads; a summary per n, JSON, JUnit XML and markdown for CI. Exit status
// as for check: 1 violated (or a model error), 3 incomplete, 0 otherwise;
// shapes the geometry condemns are listed and do not fail the sweep.

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_write.hpp"
#include "bounded_read.hpp"
#include "interrupt.hpp"
#include "commands.hpp"
#include "instance_options.hpp"
#include "option_checks.hpp"
#include "output_paths.hpp"
#include "morphcheck/checker/sweep.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/reports/junit_report.hpp"
#include "morphcheck/reports/sweep_report.hpp"
#include "size_option.hpp"
#include "sweep_case.hpp"
#include "sweep_mirror.hpp"
#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

struct SweepOptions {
  std::size_t max_robots = 0;
  std::string shapes_file;
  std::string strategies = "single,multiple";
  std::string variants = "paper";
  std::string worlds = "exclusive";
  std::string docking_give_up = std::string(model::to_string(model::kDefaultDockingGiveUp));
  std::string ks = "1";
  std::vector<std::string> faults{"none"};
  std::string properties = "all";
  std::string fairness = "weak";
  int jobs = 1;
  bool replay = false;   // replay each counterexample in Box2D (replay_option.hpp)
  std::string shard;
  bool json = false;
  std::string junit_file;
  std::string markdown_file;
  std::string traces_dir;
  std::uint64_t max_states = 0;
  std::string max_memory;
  double time_limit = 0;
  bool quiet = false;
  bool no_mirror = false;
  bool explore_all = false;
  bool no_symmetry = false;
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string word; std::getline(in, word, ',');) if (!word.empty()) out.push_back(word);
  return out;
}

/// Far more shards than shapes in any sweep (12 robots: about 10^6 trees).
constexpr std::uint64_t kMaxShards = std::uint64_t{1} << 32;

struct ShapeEntry {
  std::string sequence;
  organisms::Tree tree;
};

/// The shapes of a --shapes file, one per line: at least one, each once
/// (the same shape twice would be checked twice and counted twice).
std::vector<ShapeEntry> shapes_from_file(const std::string& file) {
  std::vector<ShapeEntry> shapes;
  std::map<std::string, int> line_of;  // sequence -> the line that named it first
  std::istringstream in(read_input_file(file, "shapes file"));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    line = line.substr(b, line.find_last_not_of(" \t\r") - b + 1);
    try {
      organisms::Shape s = organisms::resolve_shape(line);
      const auto [it, fresh] = line_of.emplace(s.tree.sequence(), number);
      if (!fresh) throw InputError(fmt::format("the same shape as line {}", it->second));
      shapes.push_back({s.tree.sequence(), std::move(s.tree)});
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}:{}: {}", file, number, e.what()));
    }
  }
  if (shapes.empty()) throw InputError(fmt::format("{}: no shape in the file (one SHAPE per line, # comments)", file));
  return shapes;
}

std::vector<ShapeEntry> shape_list(const SweepOptions& o) {
  if (!o.shapes_file.empty()) return shapes_from_file(o.shapes_file);
  std::vector<ShapeEntry> shapes;
  for (std::size_t n = 1; n <= o.max_robots; ++n) {
    organisms::for_each_tree(n, [&](const organisms::Tree& t, std::string_view seq) {
      shapes.push_back({std::string(seq), t});
      return true;
    });
  }
  return shapes;
}

std::vector<checker::SweepConfig> config_matrix(const SweepOptions& o) {
  std::vector<std::string> strategies = split(o.strategies);
  if (strategies.size() == 1 && strategies[0] == "both") strategies = {"single", "multiple"};
  std::vector<checker::SweepConfig> out;
  for (const auto& s : strategies) {
    if (!model::parse_strategy(s)) throw InputError(fmt::format("unknown --strategy '{}': expected single or multiple", s));
    for (const auto& v : split(o.variants)) {
      for (const auto& w : split(o.worlds)) {
        for (const auto& k : split(o.ks)) {
          int kk = 0;
          try {
            kk = std::stoi(k);
          } catch (const std::exception&) {
            throw InputError(fmt::format("-k: '{}' is not a number", k));
          }
          if (kk < 1 || kk > model::kMaxFreeRobots) throw InputError(fmt::format("-k: {} is not in 1..{}", kk, model::kMaxFreeRobots));
          for (const auto& f : o.faults) out.push_back({s, v, w, kk, f});
        }
      }
    }
  }
  if (out.empty()) throw InputError("the configuration matrix is empty");
  // Bad words fail here, once, not in every case.
  for (const auto& c : out) {
    build_instance({c.variant, "none", c.free_robots, c.faults, true, true, c.world, true, o.docking_give_up},
                   organisms::parse_sequence(""),
                   *model::parse_strategy(c.strategy));
  }
  return out;
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  if (text.empty()) return {0, 1};
  const auto slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : whole_number(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : whole_number(text.substr(slash + 1));
  if (!i || !n) throw InputError(fmt::format("--shard '{}': expected I/N, e.g. 2/4", text));
  if (*n < 1 || *n > kMaxShards || *i < 1 || *i > *n) {
    throw InputError(fmt::format("--shard '{}': expected 1 <= I <= N <= {}", text, kMaxShards));
  }
  return {static_cast<std::size_t>(*i - 1), static_cast<std::size_t>(*n)};
}

/// shapes done, shapes/s, time left; on stderr, only where a person watches.
class SweepProgress {
 public:
  SweepProgress(std::size_t shapes, bool enabled) : total_(shapes), enabled_(enabled && isatty(fileno(stderr)) != 0) {}
  void update(std::size_t done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0 ? static_cast<double>(done) / s : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
    fmt::print(stderr, "\rsweep [{:#<{}}{:.<{}}] {}/{} shapes, {:.1f} shapes/s, ETA {:.0f} s\033[K", "", filled, "",
               kWidth - filled, done, total_, rate, eta);
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) fmt::print(stderr, "\r\033[K");
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

/// A sweep runs thousands of searches one after the other, each growing
/// and freeing its tables: keep freed memory in the heap for the next case
/// instead of handing it back to the kernel (and faulting it in again).
/// Measured: a fifth of the CPU time of a K = 2 sweep (docs/performance.md).
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

void make_traces_dir(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw OutputError(fmt::format("--traces: cannot make the folder {}: {}", dir, error ? error.message() : "not a directory"));
  }
}

int run_sweep(const SweepOptions& o) {
  if (o.shapes_file.empty() == (o.max_robots == 0)) throw InputError("give exactly one of --max-robots N and --shapes FILE");
  refuse_overlapping_paths({{"--shapes", o.shapes_file}}, {{"--junit", o.junit_file}, {"--markdown", o.markdown_file}});
  keep_freed_memory();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ShapeEntry> shapes = shape_list(o);
  const auto [shard, shards] = parse_shard(o.shard);
  reports::SweepReport report;
  report.matrix.shapes = o.shapes_file.empty() ? fmt::format("max-robots {}", o.max_robots) : "file " + o.shapes_file;
  report.matrix.shape_count = shapes.size();
  report.matrix.configs = config_matrix(o);
  report.matrix.properties = o.properties;
  report.matrix.fairness = o.fairness;
  report.shard_index = shard;
  report.shard_count = shards;
  report.jobs = std::max(1, o.jobs);
  report.build = "morphcheck " MORPHCHECK_VERSION;

  SweepCaseDef sd;
  sd.liveness = split_liveness(o.properties, o.fairness);
  sd.def.properties = safety_mask(sd.liveness);
  sd.def.max_states = o.max_states;
  sd.def.max_memory_bytes = o.max_memory.empty() ? 0 : parse_size(o.max_memory, "--max-memory");
  sd.def.time_limit_seconds = o.time_limit;
  sd.traces_dir = o.traces_dir;
  sd.explore_all = o.explore_all;
  sd.symmetry = !o.no_symmetry;
  sd.docking_give_up = o.docking_give_up;
  ReplayTally replays;
  if (o.replay) sd.replays = &replays;
  if (!o.traces_dir.empty()) make_traces_dir(o.traces_dir);
  // A signal stops the running searches like a limit; the cases not yet
  // searched stop at once, incomplete: the report still covers them all.
  const InterruptGuard interrupt;
  sd.def.stop = InterruptGuard::flag();

  const std::vector<std::size_t> mine = checker::shard_of(shapes.size(), shard, shards);
  const std::size_t per_shape = report.matrix.configs.size();
  report.cases.resize(mine.size() * per_shape);
  for (std::size_t s = 0; s < mine.size(); ++s) {
    for (std::size_t k = 0; k < per_shape; ++k) {
      checker::SweepCase& c = report.cases[s * per_shape + k];
      c.shape_index = mine[s];
      c.sequence = shapes[mine[s]].sequence;
      c.robots = shapes[mine[s]].tree.size();
      c.config = report.matrix.configs[k];
    }
  }
  // Mirror twins (cli/sweep_mirror.hpp): under multiple entries the second
  // of a shape and its mirror image takes the first's outcome. A shard that
  // lacks the first searches it without reporting it, so that shards merge
  // into exactly the unsharded result. Off with --traces and --replay:
  // every counterexample written or replayed is then the case's own (and
  // a shard never replays another shard's).
  std::vector<std::optional<std::size_t>> representative(shapes.size());
  if (!o.no_mirror && o.traces_dir.empty() && !o.replay) {
    std::vector<organisms::Tree> trees;
    for (const ShapeEntry& e : shapes) trees.push_back(e.tree);
    representative = mirror_representatives(trees);
  }
  std::map<std::size_t, std::size_t> position;  // shape index -> its place in this shard
  for (std::size_t s = 0; s < mine.size(); ++s) position[mine[s]] = s;
  std::vector<checker::SweepCase*> searched;
  std::vector<std::pair<checker::SweepCase*, const checker::SweepCase*>> shared;  // twin, representative
  std::deque<checker::SweepCase> outside;  // representatives of another shard (stable addresses)
  std::map<std::pair<std::size_t, std::size_t>, checker::SweepCase*> outside_of;
  std::vector<std::size_t> left(mine.size(), 0);  // searched cases not yet done, per shape of this shard
  for (std::size_t s = 0; s < mine.size(); ++s) {
    for (std::size_t k = 0; k < per_shape; ++k) {
      checker::SweepCase& c = report.cases[s * per_shape + k];
      const auto rep = representative[mine[s]];
      if (!rep || !mirror_symmetric(c.config)) {
        searched.push_back(&c);
        ++left[s];
        continue;
      }
      if (const auto it = position.find(*rep); it != position.end()) {
        shared.emplace_back(&c, &report.cases[it->second * per_shape + k]);
        continue;
      }
      checker::SweepCase*& from = outside_of[{*rep, k}];
      if (!from) {
        from = &outside.emplace_back();
        from->shape_index = *rep;
        from->sequence = shapes[*rep].sequence;
        from->robots = shapes[*rep].tree.size();
        from->config = c.config;
        searched.push_back(from);
      }
      shared.emplace_back(&c, from);
    }
  }
  // Largest first, by the one estimate known before searching (the number
  // of robots: the summed states grow about tenfold per robot), so that the
  // last cases to finish are small ones and no job idles at the end. The
  // reports do not depend on the order: each case has its own slot.
  std::stable_sort(searched.begin(), searched.end(),
                   [](const checker::SweepCase* a, const checker::SweepCase* b) { return a->robots > b->robots; });
  SweepProgress progress(mine.size(), !o.quiet);
  std::size_t shapes_done = 0;
  for (std::size_t s = 0; s < mine.size(); ++s) shapes_done += left[s] == 0 ? 1 : 0;
  const checker::SweepCase* first = report.cases.data();
  checker::run_pool(
      searched.size(), o.jobs,
      [&](std::size_t i) { run_sweep_case(shapes[searched[i]->shape_index].tree, sd, *searched[i]); },
      [&](std::size_t i) {
        const checker::SweepCase* c = searched[i];
        if (c < first || c >= first + report.cases.size()) return;  // another shard's representative
        if (--left[static_cast<std::size_t>(c - first) / per_shape] == 0) progress.update(++shapes_done);
      });
  for (auto& [twin, from] : shared) {
    // A condemned shape is condemned in its own words: the geometry costs nothing.
    if (from->status == checker::CaseStatus::Condemned) {
      run_sweep_case(shapes[twin->shape_index].tree, sd, *twin);
    } else {
      take_mirror_outcome(*from, *twin);
    }
  }
  progress.finish();
  report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (o.json && o.replay) {
    // The reproduction rate, as one more key of the document.
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(reports::sweep_to_json(report));
    j["replay"] = nlohmann::ordered_json::parse(replays.json());
    std::cout << j.dump(2) << "\n";
  } else if (o.json) {
    std::cout << reports::sweep_to_json(report);
  } else {
    std::cout << escape_text(reports::sweep_to_text(report), true);  // the --shapes path is the user's
    if (o.replay) std::cout << replays.summary();
  }
  if (!o.junit_file.empty()) write_file_atomically(o.junit_file, reports::sweep_to_junit(report));
  if (!o.markdown_file.empty()) write_file_atomically(o.markdown_file, reports::sweep_to_markdown(report));
  return reports::exit_code_for(report);
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "Check every shape up to N robots over a matrix of configurations");
  cmd->footer(
      "Exit status: 0 nothing violated or incomplete (shapes the geometry condemns are listed, not failed),\n"
      "1 a property is violated or a case cannot be modelled, 3 a limit stopped a search, 2 bad input.\n"
      "See docs/ci.md.");
  cmd->add_option("--max-robots,-n", opts->max_robots, "Every shape of 1..N robots")->check(CLI::Range(1, 12));
  cmd->add_option("--shapes", opts->shapes_file, "A file with one SHAPE per line (# comments)")->check(non_empty());
  cmd->add_option("--strategy", opts->strategies, "Comma-separated: single, multiple (or both)")->capture_default_str()->check(comma_list());
  cmd->add_option("--variant", opts->variants, "Comma-separated: paper, hardened")->capture_default_str()->check(comma_list());
  cmd->add_option("--world", opts->worlds, "Comma-separated: exclusive, permissive")->capture_default_str()->check(comma_list());
  cmd->add_option("--docking-give-up", opts->docking_give_up, kDockingGiveUpHelp)->capture_default_str();
  cmd->add_option("--free-robots,-k", opts->ks, "Comma-separated K values")->capture_default_str()->check(comma_list());
  cmd->add_option("--faults", opts->faults,
                  "A fault set as for check (e.g. ir-loss,stall); repeat the option for several sets")
      ->capture_default_str()->check(comma_list());
  cmd->add_option("--property", opts->properties,
                  "Comma-separated, as for check (safety names, all, always-assemblable, eventually-assembled)")
      ->capture_default_str()->check(comma_list());
  cmd->add_option("--fairness", opts->fairness, kFairnessHelp)->capture_default_str();
  cmd->add_flag("--replay", opts->replay,
                "Replay each counterexample with the real controller in Box2D and report the reproduction rate");
  cmd->add_option("--jobs,-j", opts->jobs, "Checks run at once (one thread each)")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--shard", opts->shard, "I/N: only the shapes i with i mod N = I-1 (merge the shards' --json)")->check(non_empty());
  cmd->add_flag("--json", opts->json, "Print the morphcheck-sweep JSON report instead of the table");
  cmd->add_option("--junit", opts->junit_file, "Write JUnit XML: one test case per shape and configuration")->check(non_empty());
  cmd->add_option("--markdown", opts->markdown_file, "Write a markdown summary (e.g. to $GITHUB_STEP_SUMMARY)")->check(non_empty());
  cmd->add_option("--traces", opts->traces_dir, "Write every counterexample into this folder")->check(non_empty());
  cmd->add_option("--max-states", opts->max_states, "Per case: stop (incomplete) beyond this many states")
      ->check(unsigned_integer(0, UINT64_MAX));
  cmd->add_option("--max-memory", opts->max_memory, "Per case: stop (incomplete) beyond this much memory")
      ->check(size_value("--max-memory"));
  cmd->add_option("--time-limit", opts->time_limit, "Per case: stop (incomplete) after this many seconds")
      ->check(seconds(1.0e7));
  cmd->add_flag("--quiet,-q", opts->quiet, "No progress bar");
  cmd->add_flag("--explore-all", opts->explore_all,
                "Explore every case's whole state space; by default, without --traces and --replay, a case with "
                "always-assemblable stops once every property it asks is violated (docs/checker.md)");
  cmd->add_flag("--no-mirror", opts->no_mirror,
                "Search every shape; by default, under multiple entries, the mirror image of a shape already "
                "in the list takes its outcome (docs/checker.md)");
  cmd->add_flag("--no-symmetry", opts->no_symmetry,
                "Count every state; by default a self-mirror shape under multiple entries is searched up to its "
                "mirror image, one state per orbit, with the same verdicts (docs/checker.md)");
  cmd->callback([opts] { set_exit_code(run_sweep(*opts)); });
}

namespace {
const CommandRegistration registration{45, register_sweep_command};
}

}  // namespace morphcheck::cli
