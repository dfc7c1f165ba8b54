// dacrt-server-soak: the service's memory soak (issue 10, point 12). Starts dacrt-server (--workers 2
// --threads-per-job 1 by default) on a temporary data folder and free ports, drives it with concurrent clients,
// half over HTTP (cpp-httplib: POST /v1/jobs, the job's server-sent events until it ends, GET /v1/jobs/{id}, its
// three output files) and half over gRPC (the generated stub: SubmitJob, WatchJob, GetJob, GetImage for the three
// outputs, GetStatistics), with small jobs (48² × 2 spp by default) whose method rotates over afra, ours and embree
// and whose scene rotates over the built-in `cornell` and, when the folder has it, the bunny (uploaded once, over
// HTTP). It samples the server's resident memory (VmRSS of /proc/PID/status) after every --report-every finished
// jobs, after --baseline-at jobs and after the last one, prints the samples, the growth per job and the ratio, and
// exits 1 when the last sample is more than --max-growth above the baseline, or when any job did not succeed.
//
//   dacrt-server-soak [--jobs 5000] [--clients 24] [--baseline-at 500] [--max-growth 0.10] [--width 48]
//                     [--spp 2] [--server PATH] [--scenes DIR] [--report-every 500] [-- SERVER ARGS...]
//
// Arguments after `--` go to the server after the soak's own (--keep-finished-jobs 1000, for example).

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/client_context.h>
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "dacrt/v1/render.grpc.pb.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct Options {
  int jobs = 5000;
  int clients = 24;
  int baseline_at = 500;
  int report_every = 500;
  double max_growth = 0.10;
  int width = 48;
  int spp = 2;
  std::string server = DACRT_SERVER_EXE;
  std::string scenes = DACRT_SHARED_SCENES_DIR;
  std::vector<std::string> server_args;
  std::vector<std::string> wrapper;  ///< --wrap "heaptrack -o FILE": the server runs under it (words split on spaces)
  bool end_with_sigkill = false;     ///< for --wrap heaptrack: what is still allocated at the end shows as leaked
};

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "dacrt-server-soak: " << message
            << "\nusage: dacrt-server-soak [--jobs N] [--clients N] [--baseline-at N] [--max-growth F] [--width N]"
               " [--spp N] [--server PATH] [--scenes DIR] [--report-every N] [--wrap 'CMD ARGS'] [--end-with-sigkill yes]"
               " [-- SERVER ARGS...]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      for (++i; i < argc; ++i) o.server_args.emplace_back(argv[i]);
      break;
    }
    if (a == "--help" || a == "-h") usage("the service's memory soak");
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    const auto positive = [&](int min) {
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end != '\0' || n < min || n > 100000000) usage(a + ": " + v + " is not an integer >= " + std::to_string(min));
      return int(n);
    };
    if (a == "--jobs") o.jobs = positive(1);
    else if (a == "--clients") o.clients = positive(1);
    else if (a == "--baseline-at") o.baseline_at = positive(1);
    else if (a == "--report-every") o.report_every = positive(1);
    else if (a == "--width") o.width = positive(1);
    else if (a == "--spp") o.spp = positive(1);
    else if (a == "--max-growth") o.max_growth = std::stod(v);
    else if (a == "--server") o.server = v;
    else if (a == "--scenes") o.scenes = v;
    else if (a == "--wrap") {
      std::istringstream words(v);
      for (std::string w; words >> w;) o.wrapper.push_back(w);
    } else if (a == "--end-with-sigkill") o.end_with_sigkill = v == "1" || v == "yes";
    else usage("unknown option " + a);
  }
  if (o.baseline_at > o.jobs) usage("--baseline-at is above --jobs");
  return o;
}

/// VmRSS of a process in bytes (0 when it cannot be read).
uint64_t resident_bytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoull(line.substr(6)) * 1024;  // "VmRSS:  12345 kB"
  }
  return 0;
}

/// The dacrt-server process: `child` itself, or (under --wrap) its child or grandchild named dacrt-server.
pid_t find_server(pid_t child) {
  const auto field = [](pid_t pid, const std::string& name) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind(name + ":", 0) == 0) {
        std::string value = line.substr(name.size() + 1);
        value.erase(0, value.find_first_not_of(" \t"));
        return value;
      }
    }
    return std::string();
  };
  if (field(child, "Name") == "dacrt-server") return child;
  std::vector<pid_t> family{child};
  for (int depth = 0; depth < 2; ++depth) {
    std::vector<pid_t> next;
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
      const std::string name = e.path().filename();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      const pid_t pid = std::stoi(name);
      const std::string ppid = field(pid, "PPid");
      for (pid_t parent : family) {
        if (ppid == std::to_string(parent)) {
          if (field(pid, "Name") == "dacrt-server") return pid;
          next.push_back(pid);
        }
      }
    }
    family = next;
  }
  return child;
}

double mib(uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The server as a child process: stdout and stderr in <folder>/server.log, ports read from its listening line.
class Server {
 public:
  Server(const Options& o, const std::string& folder) : log_(folder + "/server.log") {
    std::vector<std::string> args = o.wrapper;
    const std::vector<std::string> own{o.server,    "--data-dir", folder + "/data", "--listen", "127.0.0.1:0",
                                  "--grpc-listen", "127.0.0.1:0", "--workers", "2", "--threads-per-job", "1",
                                  "--max-queued-jobs", std::to_string(std::max(256, 2 * o.clients))};
    args.insert(args.end(), own.begin(), own.end());
    args.insert(args.end(), o.server_args.begin(), o.server_args.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw std::runtime_error("cannot create " + log_);
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(126);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close_range(3, ~0U, 0);
      execvp(argv[0], argv.data());  // a --wrap command is looked up in PATH
      _exit(127);
    }
    close(fd);
    static const std::regex listening(R"(dacrt-server: listening http=\S+:(\d+) grpc=\S+:(\d+)\n)");
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (true) {
      const std::string text = read_file(log_);
      std::smatch m;
      if (std::regex_search(text, m, listening)) {
        http_port = std::stoi(m[1].str());
        grpc_port = std::stoi(m[2].str());
        server_pid_ = find_server(pid_);
        return;
      }
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_ || Clock::now() > deadline) {
        pid_ = -1;
        throw std::runtime_error("dacrt-server did not start; its output:\n" + text);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ~Server() {
    if (pid_ <= 0) return;
    if (sigkill_) {
      kill(server_pid_, SIGKILL);
    } else {
      kill(server_pid_, SIGTERM);
    }
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  pid_t pid() const { return server_pid_; }
  void end_with_sigkill() { sigkill_ = true; }
  std::string output() const { return read_file(log_); }

  int http_port = 0;
  int grpc_port = 0;

 private:
  std::string log_;
  pid_t pid_ = -1;         // our child: the server, or the wrapper running it
  pid_t server_pid_ = -1;  // the dacrt-server process
  bool sigkill_ = false;
};

struct Sample {
  int jobs;
  uint64_t rss;
};

/// What the clients share: the next job's number, the finished count, the samples and the failures.
struct Soak {
  Soak(const Options& options, pid_t pid) : o(options), server_pid(pid) {}
  const Options& o;
  pid_t server_pid;
  std::string bunny;  // its scene id, empty without the bunny
  std::atomic<int> next{0};
  std::atomic<int> finished{0};
  std::atomic<int> failed{0};
  std::mutex mutex;
  std::vector<Sample> samples;
  std::vector<std::string> failures;  // the first few, for the report

  static constexpr const char* kMethods[3] = {"afra", "ours", "embree"};

  std::string method(int n) const { return kMethods[n % 3]; }
  // Rotates the scene every third job, so that each scene gets every method.
  bool on_bunny(int n) const { return !bunny.empty() && (n / 3) % 2 == 1; }

  void fail(int n, const std::string& what) {
    ++failed;
    std::lock_guard lock(mutex);
    if (failures.size() < 10) failures.push_back("job " + std::to_string(n) + ": " + what);
  }
  void done() {
    const int count = ++finished;
    if (count == o.baseline_at || count % o.report_every == 0 || count == o.jobs) {
      const uint64_t rss = resident_bytes(server_pid);
      std::lock_guard lock(mutex);
      samples.push_back({count, rss});
      std::printf("  %5d jobs: VmRSS %7.1f MiB\n", count, mib(rss));
      std::fflush(stdout);
    }
  }
};

json http_job_body(const Soak& s, int n) {
  json body = {{"sceneId", s.on_bunny(n) ? s.bunny : "cornell"}, {"width", s.o.width}, {"height", s.o.width},
               {"spp", s.o.spp}, {"method", s.method(n)}, {"clientToken", "soak-" + std::to_string(n)},
               {"labels", {{"soak", "http"}}}};
  if (s.on_bunny(n)) body["environment"] = {{"radiance", {{"x", 1}, {"y", 1}, {"z", 1}}}};
  return body;
}

void http_worker(Soak& s, int port) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(120, 0);
  for (int n; (n = s.next++) < s.o.jobs;) {
    const auto posted = client.Post("/v1/jobs", http_job_body(s, n).dump(), "application/json");
    if (!posted || posted->status != 202) {
      s.fail(n, "POST /v1/jobs: " + (posted ? std::to_string(posted->status) + " " + posted->body
                                            : httplib::to_string(posted.error())));
      s.done();
      continue;
    }
    const std::string id = json::parse(posted->body).at("id");
    // The job's event stream until it ends (after a final state).
    std::string events;
    const auto streamed = client.Get("/v1/jobs/" + id + "/events", [&](const char* data, size_t size) {
      events.append(data, size);
      return true;
    });
    if (!streamed || streamed->status != 200) {
      s.fail(n, "GET events: " + (streamed ? std::to_string(streamed->status) : httplib::to_string(streamed.error())));
    }
    const auto got = client.Get("/v1/jobs/" + id);
    const std::string state = got && got->status == 200 ? json::parse(got->body).value("state", "") : "";
    if (state != "JOB_STATE_SUCCEEDED") {
      s.fail(n, "HTTP job " + id + " ended " + (got ? got->body : "(no answer)"));
    } else {
      for (const char* file : {"image.exr", "stats.json", "preview.png"}) {
        const auto out = client.Get("/v1/jobs/" + id + "/" + file);
        if (!out || out->status != 200 || out->body.empty()) s.fail(n, std::string("GET ") + file);
      }
    }
    s.done();
  }
}

std::unique_ptr<grpc::ClientContext> context() {
  auto c = std::make_unique<grpc::ClientContext>();
  c->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  return c;
}

void grpc_worker(Soak& s, const std::shared_ptr<grpc::Channel>& channel) {
  const auto stub = dacrt::v1::RenderService::NewStub(channel);
  for (int n; (n = s.next++) < s.o.jobs;) {
    dacrt::v1::SubmitJobRequest request;
    dacrt::v1::RenderJob& spec = *request.mutable_job();
    spec.set_scene_id(s.on_bunny(n) ? s.bunny : "cornell");
    spec.set_width(s.o.width);
    spec.set_height(s.o.width);
    spec.set_spp(s.o.spp);
    spec.set_method(s.method(n));
    spec.set_client_token("soak-" + std::to_string(n));
    (*spec.mutable_labels())["soak"] = "grpc";
    if (s.on_bunny(n)) {
      auto& r = *spec.mutable_environment()->mutable_radiance();
      r.set_x(1);
      r.set_y(1);
      r.set_z(1);
    }
    dacrt::v1::Job job;
    grpc::Status status = stub->SubmitJob(context().get(), request, &job);
    if (!status.ok()) {
      s.fail(n, "SubmitJob: " + status.error_message());
      s.done();
      continue;
    }
    const std::string id = job.id();
    {
      dacrt::v1::WatchJobRequest watch;
      watch.set_id(id);
      const auto c = context();
      auto reader = stub->WatchJob(c.get(), watch);
      while (reader->Read(&job)) {
      }
      status = reader->Finish();
      if (!status.ok()) s.fail(n, "WatchJob: " + status.error_message());
    }
    dacrt::v1::GetJobRequest get;
    get.set_id(id);
    status = stub->GetJob(context().get(), get, &job);
    if (!status.ok() || job.state() != dacrt::v1::JOB_STATE_SUCCEEDED) {
      s.fail(n, "gRPC job " + id + " ended " + dacrt::v1::JobState_Name(job.state()) + " " + job.error());
    } else {
      for (const auto kind : {dacrt::v1::OUTPUT_KIND_EXR, dacrt::v1::OUTPUT_KIND_PREVIEW_PNG,
                              dacrt::v1::OUTPUT_KIND_STATS_JSON}) {
        dacrt::v1::GetImageRequest image;
        image.set_job_id(id);
        image.set_kind(kind);
        const auto c = context();
        auto reader = stub->GetImage(c.get(), image);
        dacrt::v1::ImageChunk chunk;
        size_t bytes = 0;
        while (reader->Read(&chunk)) bytes += chunk.data().size();
        if (!reader->Finish().ok() || bytes == 0) s.fail(n, "GetImage " + dacrt::v1::OutputKind_Name(kind));
      }
      dacrt::v1::GetStatisticsRequest stats_request;
      stats_request.set_job_id(id);
      dacrt::v1::Statistics stats;
      if (!stub->GetStatistics(context().get(), stats_request, &stats).ok()) s.fail(n, "GetStatistics");
    }
    s.done();
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::string folder = (std::filesystem::temp_directory_path() / "dacrt-soak-XXXXXX").string();
  if (!mkdtemp(folder.data())) {
    std::perror("dacrt-server-soak: mkdtemp");
    return 2;
  }
  int code = 0;
  try {
    Server server(o, folder);
    if (o.end_with_sigkill) server.end_with_sigkill();
    Soak s(o, server.pid());
    const std::filesystem::path bunny = std::filesystem::path(o.scenes) / "bunny.glb";
    if (std::filesystem::exists(bunny)) {
      httplib::Client client("127.0.0.1", server.http_port);
      const auto up = client.Post("/v1/scenes?name=bunny.glb", read_file(bunny.string()), "model/gltf-binary");
      if (!up || (up->status != 201 && up->status != 200)) throw std::runtime_error("uploading the bunny failed");
      s.bunny = json::parse(up->body).at("id");
    }
    const uint64_t idle = resident_bytes(server.pid());
    std::printf("dacrt-server-soak: %d jobs (%d² × %d spp; afra/ours/embree; cornell%s), %d clients (%d HTTP, %d "
                "gRPC), server pid %d --workers 2 --threads-per-job 1; VmRSS before the first job %.1f MiB\n",
                o.jobs, o.width, o.spp, s.bunny.empty() ? ", no bunny (not found)" : " and the bunny", o.clients,
                (o.clients + 1) / 2, o.clients / 2, int(server.pid()), mib(idle));
    std::fflush(stdout);

    const auto channel = grpc::CreateChannel("127.0.0.1:" + std::to_string(server.grpc_port),
                                             grpc::InsecureChannelCredentials());
    const Clock::time_point start = Clock::now();
    std::vector<std::thread> clients;
    for (int i = 0; i < o.clients; ++i) {
      if (i % 2 == 0) {
        clients.emplace_back([&] { http_worker(s, server.http_port); });
      } else {
        clients.emplace_back([&] { grpc_worker(s, channel); });
      }
    }
    for (std::thread& t : clients) t.join();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    // After the last job: the workers are idle again; give a freed job's memory a moment to go back.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const uint64_t last = resident_bytes(server.pid());

    uint64_t baseline = 0;
    for (const Sample& sample : s.samples) {
      if (sample.jobs == o.baseline_at) baseline = sample.rss;
    }
    const double ratio = baseline ? double(last) / double(baseline) : 0.0;
    const double per_job = o.jobs > o.baseline_at ? (double(last) - double(baseline)) / (o.jobs - o.baseline_at) : 0;
    std::printf("dacrt-server-soak: %d jobs in %.1f s (%.1f jobs/s), %d failed\n", o.jobs, seconds, o.jobs / seconds,
                s.failed.load());
    std::printf("VmRSS after job %d: %.1f MiB; after the last job (%d): %.1f MiB; ratio %.3f (limit %.3f); "
                "%+.0f bytes per job after job %d\n",
                o.baseline_at, mib(baseline), o.jobs, mib(last), ratio, 1.0 + o.max_growth, per_job, o.baseline_at);
    for (const std::string& f : s.failures) std::printf("  failure: %s\n", f.c_str());
    if (s.failed > 0) code = 1;
    if (baseline == 0 || last == 0) {
      std::printf("dacrt-server-soak: FAIL: could not read the server's VmRSS\n");
      code = 1;
    } else if (ratio > 1.0 + o.max_growth) {
      std::printf("dacrt-server-soak: FAIL: resident memory grew by %.1f %% after job %d\n", (ratio - 1) * 100,
                  o.baseline_at);
      code = 1;
    }
    if (code == 0) std::printf("dacrt-server-soak: PASS\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dacrt-server-soak: %s\n", e.what());
    code = 2;
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  return code;
}
