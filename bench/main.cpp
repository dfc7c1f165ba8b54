// dacrt-bench: times closest-hit tracing with the DACRT methods and Embree over the seed paper's workloads
// (image sizes x ray kinds, Nabata et al. 2013 §5) and checks that the methods agree. Usage: --help.

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_runner.h"
#include "dynamic_bench.h"
#include "dynamic_report_json.h"
#include "dynamic_report_table.h"
#include "machine_info.h"
#include "report_json.h"
#include "report_profile.h"
#include "report_table.h"

namespace {

/// The machine and the settings every timing depends on, first in the log.
void print_run_header(const dacrt::bench::BenchOptions& options) {
  const dacrt::bench::MachineInfo machine = dacrt::bench::probe_machine();
  std::cerr << "dacrt-bench on " << machine.cpu_model << " (" << machine.logical_cpus << " logical CPUs), isa "
            << dacrt::bench::isa_name(options.isa) << ", threads " << options.threads << ", repeat "
            << options.repeat << "\n";
}

/// 3 when DACRT methods disagreed (after saying so), else 0.
int exit_status(size_t dacrt_disagreements) {
  if (dacrt_disagreements == 0) return 0;
  std::cout << "WARNING: " << dacrt_disagreements
            << " DACRT results disagree with the reference DACRT method (see the log above)\n";
  return 3;
}

/// dacrt-bench --frames: the dynamic benchmark (dynamic_bench.h). A frame range past the animation's end is
/// a bad argument (2), found once the file is read.
int run_dynamic(const dacrt::bench::BenchOptions& options) {
  using namespace dacrt::bench;
  try {
    print_run_header(options);
    const DynamicRun run = run_dynamic_benchmark(options, std::cerr);
    print_dynamic_table(run, std::cout);
    if (!options.json_path.empty()) {
      write_dynamic_report(run, options, options.json_path);
      std::cerr << "wrote " << run.frames.size() << " frames to " << options.json_path << "\n";
    }
    return exit_status(run.dacrt_disagreements);
  } catch (const std::invalid_argument& e) {
    std::cerr << "dacrt-bench: " << e.what() << "\n" << "run 'dacrt-bench --help' for usage\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dacrt-bench: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dacrt::bench;
  BenchOptions options;
  try {
    options = parse_bench_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::invalid_argument& e) {
    std::cerr << "dacrt-bench: " << e.what() << "\n" << "run 'dacrt-bench --help' for usage\n";
    return 2;
  }
  if (options.help) {
    std::cout << bench_usage();
    return 0;
  }
  if (options.frames) return run_dynamic(options);
  try {
    print_run_header(options);
    const BenchRun run = run_benchmark(options, std::cerr);
    print_table(run.results, options.methods, std::cout);
    print_summary(run.results, options.methods, std::cout);
    if (options.profile) print_profiles(run.results, std::cout);
    if (!options.json_path.empty()) {
      write_json_report(run.results, options, options.json_path);
      std::cerr << "wrote " << run.results.size() << " results to " << options.json_path << "\n";
    }
    return exit_status(run.dacrt_disagreements);
  } catch (const std::exception& e) {
    std::cerr << "dacrt-bench: " << e.what() << "\n";
    return 1;
  }
}
