// The roofline of a step: for each stage (solver/step_stages.hpp) and for the whole step, the
// time per step, the bytes moved and flops per particle-step (bench/step_traffic.hpp), and the
// fraction of this machine's memory bandwidth (a STREAM-like triad) and of its peak
// arithmetic on the kernel path's registers (bench/machine_limits.hpp) that it reaches, both
// measured in the same run, at each thread count. Runs the kernel path DEMDFN_ISA forces (else
// the best this processor runs).
//   demdfn_roofline [--out FILE.csv] [--cases paper,million] [--threads 1,2] [--reps N]
// Writes one CSV row per (case, variant, threads, stage); bench/roofline.sh runs it for each
// path and writes bench/results/roofline.csv.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_models.hpp"
#include "core/error.hpp"
#include "core/instruction_set.hpp"
#include "core/parallel.hpp"
#include "machine_limits.hpp"
#include "step_traffic.hpp"

namespace {

using namespace demdfn;
using demdfn::bench::Traffic;

struct Options {
  std::string out;
  std::vector<std::string> cases{"paper", "million"};
  std::vector<int> threads{1, 2};
  int reps = 5;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ',');) parts.push_back(p);
  return parts;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const bool has_value = k + 1 < argc;
    if (arg == "--out" && has_value) {
      o.out = argv[++k];
    } else if (arg == "--cases" && has_value) {
      o.cases = split(argv[++k]);
    } else if (arg == "--threads" && has_value) {
      o.threads.clear();
      for (const std::string& t : split(argv[++k])) o.threads.push_back(std::stoi(t));
    } else if (arg == "--reps" && has_value) {
      o.reps = std::stoi(argv[++k]);
    } else {
      throw Error("unknown or incomplete argument '" + arg +
                  "' (usage: demdfn_roofline [--out FILE.csv] [--cases paper,million] "
                  "[--threads 1,2] [--reps N])");
    }
  }
  for (const std::string& c : o.cases)
    if (c != "paper" && c != "million")
      throw Error("--cases: unknown case '" + c + "' (paper, million)");
  return o;
}

std::string first_line_of(const char* path, const char* prefix) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line.substr(line.find(':') + 1);
  return "";
}

double load_1min() {
  std::ifstream in("/proc/loadavg");
  double load = -1.0;
  in >> load;
  return load;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Per-stage seconds per step: the median over `reps` runs of `steps` steps each.
StageTimes time_stages(const Model& start, int steps, int reps) {
  Model m = start;
  m.step();  // first rebuild, page faults
  std::vector<StageTimes> runs;
  for (int r = 0; r < reps; ++r) {
    m.reset_stage_times();
    m.time_stages(true);
    for (int s = 0; s < steps; ++s) m.step();
    m.time_stages(false);
    runs.push_back(m.stage_times());
  }
  StageTimes per_step;
  for (std::size_t s = 0; s < kStepStages; ++s) {
    std::vector<double> v;
    for (const StageTimes& t : runs) v.push_back(t.seconds[s] / static_cast<double>(t.steps));
    per_step.seconds[s] = median(v);
  }
  per_step.steps = 1;
  return per_step;
}

struct Row {
  std::string stage;
  double seconds;
  Traffic traffic;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const InstructionSet set = kernel_instruction_set();
    std::string cpu = first_line_of("/proc/cpuinfo", "model name");
    cpu.erase(0, cpu.find_first_not_of(' '));
    char date[16];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
    std::vector<std::string> lines;
    lines.push_back(
        "date,cpu,isa,load_1min,case,variant,particles,threads,stage,ms_per_step,"
        "bytes_per_particle_step,flops_per_particle_step,gb_per_s,triad_gb_per_s,"
        "bandwidth_fraction,gflop_per_s,peak_gflop_per_s,peak_fraction");
    for (int threads : o.threads) {
      const double triad = bench::triad_gb_per_s(threads);
      const double peak = bench::peak_gflop_per_s(set, threads);
      fmt::print(
          "{} path, {} thread(s): triad {:.1f} GB/s, peak {:.1f} GFLOP/s (add and multiply)\n",
          name_of(set), threads, triad, peak);
      for (const std::string& c : o.cases)
        for (const bool contacts : {false, true}) {
          const bool paper = c == "paper";
          set_thread_count(threads);
          const Model& model =
              bench::prototype(paper ? bench::kPaperSide : bench::kMillionSide, contacts);
          const StageTimes t = time_stages(model, paper ? 400 : 10, o.reps);
          const double n = static_cast<double>(model.particles.size());
          const double other = t[StepStage::rebuild] + t[StepStage::cracks] + t[StepStage::walls] +
                               t[StepStage::grips] + t[StepStage::boundary];
          std::vector<Row> rows = {
              {"bonds", t[StepStage::bonds], bench::bond_traffic(model)},
              {"contacts", t[StepStage::contacts], bench::contact_traffic(model)},
              {"gather", t[StepStage::gather], bench::gather_traffic(model)},
              {"motion", t[StepStage::motion], bench::motion_traffic(model)},
              {"other", other, {}}};
          Row step{"step", t.total(), {}};
          for (const Row& r : rows) {
            step.traffic.bytes += r.traffic.bytes;
            step.traffic.flops += r.traffic.flops;
          }
          rows.push_back(step);
          fmt::print("  {} {} ({:.0f} disks): {:>8} {:>9} {:>10} {:>10} {:>8} {:>7} {:>9} {:>7}\n",
                     c, contacts ? "contacts" : "bonded", n, "stage", "ms/step", "B/p-step",
                     "flop/p-step", "GB/s", "of BW", "GFLOP/s", "of peak");
          for (const Row& r : rows) {
            if (r.stage == "contacts" && r.traffic.bytes == 0.0) continue;
            if (r.stage == "bonds" && r.traffic.bytes == 0.0) continue;
            const double gb = r.seconds > 0.0 ? r.traffic.bytes / r.seconds * 1e-9 : 0.0;
            const double gf = r.seconds > 0.0 ? r.traffic.flops / r.seconds * 1e-9 : 0.0;
            fmt::print(
                "  {:>40} {:>9.4f} {:>10.1f} {:>10.1f} {:>8.1f} {:>6.0f}% {:>9.2f} {:>6.1f}%\n",
                r.stage, 1e3 * r.seconds, r.traffic.bytes / n, r.traffic.flops / n, gb,
                100.0 * gb / triad, gf, 100.0 * gf / peak);
            lines.push_back(fmt::format(
                "{},{},{},{:.2f},{},{},{:.0f},{},{},{:.4g},{:.4g},{:.4g},{:.4g},{:.4g},{:.3f},{:."
                "4g},"
                "{:.4g},{:.4f}",
                date, cpu, name_of(set), load_1min(), c, contacts ? "contacts" : "bonded", n,
                threads, r.stage, 1e3 * r.seconds, r.traffic.bytes / n, r.traffic.flops / n, gb,
                triad, gb / triad, gf, peak, gf / peak));
          }
        }
    }
    if (!o.out.empty()) {
      std::ofstream out(o.out);
      for (const std::string& l : lines) out << l << '\n';
      if (!out) throw Error("cannot write '" + o.out + "'");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demdfn_roofline: %s\n", e.what());
    return 1;
  }
  return 0;
}
