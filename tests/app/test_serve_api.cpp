// `sccmix serve`: the JSON API over HTTP, against the built executable started as a child
// process on a free port (--port 0) with its own project database: the security checks
// (Host, Origin, token, body size), bad input answered 400 naming the field, the design of
// grade 60, the simulation queue (full: 429; cancel; a coarse run that completes and is
// listed), a clean stop on SIGTERM, and a bounded load test that reports its latencies.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "CliRunner.h"

extern char** environ;

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

/// `sccmix serve --port 0` with its own database; its first lines give the port and token.
class ServeProcess {
 public:
  explicit ServeProcess(const std::vector<std::string>& extra = {}) {
    static int counter = 0;
    db_ = sccmix_test::tempDir() + "/serve" + std::to_string(::getpid()) + "_" +
          std::to_string(counter++) + ".db";
    std::vector<std::string> args = {SCCMIX_EXE, "--data-dir", SCCMIX_DATA_DIR, "--db",
                                     db_,        "serve",      "--port",        "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int out[2];
    if (::pipe(out) != 0) return;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    if (::posix_spawn(&pid_, SCCMIX_EXE, &fa, nullptr, argv.data(), environ) != 0) pid_ = 0;
    posix_spawn_file_actions_destroy(&fa);
    ::close(out[1]);
    out_ = ::fdopen(out[0], "r");
    char line[512];
    const std::regex address(R"(http://127\.0\.0\.1:([0-9]+)/)"), token("^token: ([0-9a-f]+)");
    std::smatch m;
    for (int i = 0; i < 3 && out_ && std::fgets(line, sizeof line, out_); ++i) {
      const std::string s = line;
      if (std::regex_search(s, m, address)) port_ = std::stoi(m[1].str());
      if (std::regex_search(s, m, token)) token_ = m[1].str();
    }
  }
  ~ServeProcess() {
    if (pid_ > 0 && !stopped_) stop(SIGTERM);
    if (out_) std::fclose(out_);
  }
  /// Sends `signal` and waits; the exit status.
  int stop(int signal) {
    ::kill(pid_, signal);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    stopped_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  bool ok() const { return pid_ > 0 && port_ > 0 && !token_.empty(); }
  int port() const { return port_; }
  const std::string& token() const { return token_; }
  const std::string& db() const { return db_; }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(120, 0);
    return c;
  }
  httplib::Headers auth() const { return {{"X-Sccmix-Token", token_}}; }
  httplib::Result post(const std::string& path, const json& body) const {
    return client().Post(path.c_str(), auth(), body.dump(), "application/json");
  }

 private:
  pid_t pid_ = 0;
  FILE* out_ = nullptr;
  int port_ = 0;
  std::string token_, db_;
  bool stopped_ = false;
};

json body(const httplib::Result& r) {
  return r ? json::parse(r->body, nullptr, false) : json();
}

/// Polls a simulation job until it is over (or the time runs out); its last JSON.
json waitForJob(const ServeProcess& s, std::int64_t id, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  json j;
  while (Clock::now() < end) {
    j = body(s.client().Get(("/api/simulations/" + std::to_string(id)).c_str()));
    const std::string st = j.value("state", "");
    if (st != "queued" && st != "running") return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return j;
}

}  // namespace

TEST(ServeApi, RefusesAForeignHostOrOriginAndAStateChangeWithoutTheToken) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  auto c = s.client();
  auto good = c.Get("/api/materials");
  ASSERT_TRUE(good);
  EXPECT_EQ(good->status, 200);
  EXPECT_TRUE(body(good)["materials"].size() > 5);
  // DNS rebinding: another name for 127.0.0.1
  auto host = c.Get("/api/materials", {{"Host", "attacker.example:" + std::to_string(s.port())}});
  ASSERT_TRUE(host);
  EXPECT_EQ(host->status, 403);
  EXPECT_NE(body(host).value("error", "").find("attacker.example"), std::string::npos);
  auto origin = c.Get("/api/materials", {{"Origin", "http://attacker.example"}});
  ASSERT_TRUE(origin);
  EXPECT_EQ(origin->status, 403);
  const std::string recipe = json{{"ref", "mix4"}}.dump();
  auto none = c.Post("/api/viscosity", recipe, "application/json");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 403);
  EXPECT_NE(body(none).value("error", "").find("X-Sccmix-Token"), std::string::npos);
  auto wrong = c.Post("/api/viscosity", {{"X-Sccmix-Token", std::string(32, '0')}}, recipe,
                      "application/json");
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 403);
  auto del = c.Delete("/api/project/recipe/1");
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 403);
  auto ok = s.post("/api/viscosity", {{"ref", "mix4"}});
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  // the CLI's JSON keys and figures: Mix 4's viscosity as `sccmix viscosity mix4 --json`
  const CliResult cli = runSccmix({"viscosity", "mix4", "--json"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  EXPECT_EQ(body(ok), json::parse(cli.out));
  // the page carries the token; the app's files are served with a policy of their own
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("content=\"" + s.token() + "\""), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Security-Policy").find("default-src 'self'"),
            std::string::npos);
}

TEST(ServeApi, APortInUseIsAFileErrorNotASharedPort) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  // a server that shared the port would run on: `timeout` ends it (exit 124)
  const CliResult second = sccmix_test::runShell(
      "timeout 20 \"$SCCMIX\" serve --port " + std::to_string(s.port()), s.db() + ".second");
  EXPECT_EQ(second.exit_code, 3) << second.out << second.err;
  EXPECT_NE(second.err.find("cannot listen on 127.0.0.1:" + std::to_string(s.port())),
            std::string::npos)
      << second.err;
}

TEST(ServeApi, RefusesAnOversizedBodyWith413) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  const std::string big = "{\"ref\": \"mix4\", \"pad\": \"" + std::string(2u << 20, 'x') + "\"}";
  auto r = s.client().Post("/api/viscosity", s.auth(), big, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
}

TEST(ServeApi, BadInputIs400NamingTheFieldValueAndLimit) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  struct Case {
    const char* path;
    json request;
    const char* field;
    const char* inMessage;  ///< the value or the limit
  };
  const std::vector<Case> cases = {
      {"/api/viscosity", {{"ref", "mix4"}, {"phi_max", 2}}, "phi_max", "0.95"},
      {"/api/viscosity",
       {{"ref", "mix4"}, {"paste_viscosity_pa_s", -1}},
       "paste_viscosity_pa_s",
       "-1"},
      {"/api/viscosity", {{"ref", "no-such-mix"}}, "ref", "mix4"},
      {"/api/viscosity", {{"ref", "/etc/passwd"}}, "ref", "/etc/passwd"},
      {"/api/viscosity", {{"recipe", {{"kg_per_m3", {{"cement", -5}}}}}}, "", "cement"},
      {"/api/viscosity", {{"ref", "mix4"}, {"colour", "red"}}, "colour", "unknown field"},
      {"/api/design", {{"grade", "60"}, {"count", 0}}, "count", "0"},
      {"/api/design", {{"grade", "60"}, {"count", 2.5}}, "count", "2.5"},
      {"/api/design", {{"grade", "999"}}, "grade", "999"},
      {"/api/design", {{"grade", "60"}, {"tolerance_pct", 70}}, "tolerance_pct", "50"},
      {"/api/design", {{"grade", "60"}, {"strength_mpa", 70}}, "", "strength_mpa"},
      {"/api/design", {{"grade", 60}}, "grade", "string"},
      {"/api/mix-table", {{"grades", {"60"}}, {"count", 99}}, "count", "20"},
      {"/api/simulations",
       {{"scene", "slump"}, {"ref", "mix4"}, {"particles", 10}},
       "particles",
       "200"},
      {"/api/simulations", {{"scene", "slump"}, {"ref", "mix4"}, {"until_s", -1}}, "until_s", "-1"},
      {"/api/simulations",
       {{"scene", "slump"}, {"ref", "mix4"}, {"gate_speed_m_s", 1}},
       "gate_speed_m_s",
       "gate_speed_m_s"},
      {"/api/simulations", {{"scene", "wave"}, {"ref", "mix4"}}, "scene", "wave"},
  };
  for (const Case& c : cases) {
    auto r = s.post(c.path, c.request);
    ASSERT_TRUE(r) << c.path;
    const json j = body(r);
    EXPECT_EQ(r->status, 400) << c.path << " " << c.request.dump() << " -> " << r->body;
    if (*c.field) {
      EXPECT_EQ(j.value("field", ""), c.field) << r->body;
    }
    EXPECT_NE(j.value("error", "").find(c.inMessage), std::string::npos) << r->body;
  }
  auto syntax = s.client().Post("/api/design", s.auth(), "{\"grade\": ", "application/json");
  ASSERT_TRUE(syntax);
  EXPECT_EQ(syntax->status, 400);
  EXPECT_NE(body(syntax).value("error", "").find("line 1"), std::string::npos) << syntax->body;
  auto missing = s.client().Get("/api/project/design/999");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST(ServeApi, DesignOfGrade60GivesFourMixesOfOneCubicMetreStoredInTheProject) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  auto r = s.post("/api/design", {{"grade", "60"}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json d = body(r);
  ASSERT_EQ(d["mixes"].size(), 4u);
  for (const auto& m : d["mixes"]) EXPECT_NEAR(m["volume_m3"].get<double>(), 1.0, 5e-4);
  EXPECT_EQ(d["grade"], "60");
  ASSERT_TRUE(d["design_id"].is_string());
  // the CLI's table: a column per mix, the volume row rounded as the CLI prints it
  EXPECT_EQ(d["table"]["header"].size(), 5u);
  bool volume = false;
  for (const auto& row : d["table"]["rows"])
    if (row[0] == "volume (m3)") {
      volume = true;
      for (int k = 1; k <= 4; ++k) EXPECT_EQ(row[k].get<std::string>().substr(0, 5), "1.000");
    }
  EXPECT_TRUE(volume);
  const json designs = body(s.client().Get("/api/project/designs"));
  ASSERT_EQ(designs["designs"].size(), 1u);
  EXPECT_EQ(designs["designs"][0]["id"], d["design_id"]);
  const std::string n = d["design_id"].get<std::string>().substr(7);
  // a mix of it evaluates as the recipe page shows it: the design's viscosity
  auto e = s.post("/api/recipe/evaluate", {{"ref", "design:" + n + ":2"}});
  ASSERT_TRUE(e);
  ASSERT_EQ(e->status, 200) << e->body;
  EXPECT_NEAR(body(e)["viscosity"]["plastic_viscosity_pa_s"].get<double>(),
              d["mixes"][1]["plastic_viscosity_pa_s"].get<double>(), 1e-9);
  EXPECT_NEAR(body(e)["summary"]["total_volume_m3"].get<double>(), 1.0, 5e-4);
  // deleting the design deletes its mixes
  auto gone = s.client().Delete(("/api/project/design/" + n).c_str(), s.auth());
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->status, 200) << gone->body;
  EXPECT_EQ(body(s.client().Get("/api/project"))["counts"]["recipes"], 0);
}

TEST(ServeApi, AFullQueueIs429AndCancelledRunsAreStoredAsInterrupted) {
  ServeProcess s({"--max-queued", "1"});
  ASSERT_TRUE(s.ok());
  // a run long enough to be still running: the default resolution, 10 simulated seconds
  const json longRun = {{"scene", "slump"}, {"ref", "mix4"}, {"until_s", 10}};
  auto a = s.post("/api/simulations", longRun);
  ASSERT_TRUE(a);
  ASSERT_EQ(a->status, 202) << a->body;
  auto b = s.post("/api/simulations", longRun);
  ASSERT_TRUE(b);
  ASSERT_EQ(b->status, 202) << b->body;
  auto c = s.post("/api/simulations", longRun);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->status, 429) << c->body;
  EXPECT_NE(body(c).value("error", "").find("full"), std::string::npos);
  const std::int64_t ida = body(a)["id"], idb = body(b)["id"];
  auto cb = s.post("/api/simulations/" + std::to_string(idb) + "/cancel", json::object());
  ASSERT_TRUE(cb);
  EXPECT_EQ(cb->status, 200);
  EXPECT_EQ(body(cb)["state"], "cancelled");
  // wait until the run has started stepping, then cancel it: the CLI stores it as interrupted
  const auto end = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < end &&
         body(s.client().Get(("/api/simulations/" + std::to_string(ida)).c_str()))["steps"] == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto ca = s.post("/api/simulations/" + std::to_string(ida) + "/cancel", json::object());
  ASSERT_TRUE(ca);
  EXPECT_EQ(ca->status, 200);
  const json done = waitForJob(s, ida, 60);
  EXPECT_EQ(done["state"], "cancelled") << done.dump();
  ASSERT_TRUE(done["run_id"].is_string()) << done.dump();
  EXPECT_EQ(done["result"]["interrupted"], true);
  EXPECT_EQ(body(s.client().Get("/api/project/runs"))["runs"].size(), 1u);
}

TEST(ServeApi, ACoarseSlumpRunCompletesIsListedAndReportedAndSigtermStopsCleanly) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  auto r = s.post("/api/simulations",
                  {{"scene", "slump"}, {"ref", "mix4"}, {"particles", 2000}, {"until_s", 0.3}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const json done = waitForJob(s, body(r)["id"], 90);
  ASSERT_EQ(done["state"], "done") << done.dump();
  EXPECT_NEAR(done["result"]["simulated_time_s"].get<double>(), 0.3, 0.02);
  EXPECT_GT(done["result"]["spread_mm"].get<double>(), 100);
  const std::string run = done["run_id"];
  const json list = body(s.client().Get("/api/simulations"));
  ASSERT_EQ(list["runs"].size(), 1u);
  EXPECT_EQ(list["runs"][0]["id"], run);
  auto report = s.client().Get(("/api/report/run/" + run.substr(4)).c_str());
  ASSERT_TRUE(report);
  EXPECT_EQ(report->status, 200);
  EXPECT_NE(report->body.find("<svg "), std::string::npos);
  // a run that is going when SIGTERM comes is stored before the server ends
  auto longRun = s.post("/api/simulations", {{"scene", "slump"}, {"ref", "mix4"}, {"until_s", 10}});
  ASSERT_TRUE(longRun);
  const auto end = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < end &&
         body(s.client().Get(("/api/simulations/" + std::to_string(body(longRun)["id"].get<int>()))
                                 .c_str()))["steps"] == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(s.stop(SIGTERM), 0);
  const CliResult runs = runSccmixWith({"db", "list", "runs", "--json"}, s.db());
  ASSERT_EQ(runs.exit_code, 0) << runs.err;
  EXPECT_EQ(json::parse(runs.out)["runs"].size(), 2u);
}

TEST(ServeLoad, FiveHundredRequestsFromTwentyClientsToTheViscosityAndDesignEndpoints) {
  ServeProcess s;
  ASSERT_TRUE(s.ok());
  constexpr int kClients = 20, kRequests = 500;
  // every 25th request a design (an NLopt search of 2 mixes); the others viscosities
  std::atomic<int> next{0}, failures{0};
  std::vector<double> latency_ms(kRequests, 0.0);
  std::vector<std::thread> clients;
  const auto start = Clock::now();
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&] {
      httplib::Client client("127.0.0.1", s.port());
      client.set_read_timeout(120, 0);
      for (int i; (i = next++) < kRequests;) {
        const bool design = i % 25 == 0;
        const json request = design ? json{{"grade", "60"}, {"count", 2}}
                                    : json{{"ref", "mix" + std::to_string(1 + i % 8)}};
        const auto t0 = Clock::now();
        auto r = client.Post(design ? "/api/design" : "/api/viscosity", s.auth(), request.dump(),
                             "application/json");
        latency_ms[i] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (!r || r->status != 200) {
          ++failures;
          std::printf("request %d failed: %s\n", i,
                      r ? (std::to_string(r->status) + " " + r->body).c_str()
                        : httplib::to_string(r.error()).c_str());
        }
      }
    });
  for (auto& t : clients) t.join();
  const double total_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::vector<double> sorted = latency_ms;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double p99 = sorted[static_cast<std::size_t>(std::ceil(0.99 * sorted.size())) - 1];
  const auto over = std::count_if(sorted.begin(), sorted.end(), [](double t) { return t > 500; });
  std::printf(
      "serve load: %d requests (%d designs) from %d clients in %.2f s: median %.1f ms, p99 "
      "%.1f ms, max %.1f ms, %ld over 500 ms, %d failed\n",
      kRequests, kRequests / 25, kClients, total_s, median, p99, sorted.back(),
      static_cast<long>(over), failures.load());
  EXPECT_EQ(failures.load(), 0);
}
