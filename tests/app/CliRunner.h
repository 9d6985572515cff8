#pragma once
// End-to-end helper: runs the built sccmix executable and captures its exit
// code, stdout and stderr. Compile definitions (tests/app/CMakeLists.txt):
//   SCCMIX_EXE       the sccmix binary ($<TARGET_FILE:sccmix>)
//   SCCMIX_DATA_DIR  the source data/ directory
// Every run gets SCCMIX_DATA_DIR and SCCMIX_DB in its environment; the
// database is a per-test-process temporary file (never ./sccmix.db). An
// explicit --db or --data-dir in `args` (before the subcommand) wins.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef SCCMIX_EXE
#error "SCCMIX_EXE must be defined (path of the sccmix executable)"
#endif
#ifndef SCCMIX_DATA_DIR
#error "SCCMIX_DATA_DIR must be defined (the source data directory)"
#endif

namespace sccmix_test {

struct CliResult {
  int exit_code = -1;  ///< the process exit status; 128+N when killed by signal N
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// A temporary directory for this test process, created once (mkdtemp) and
/// removed when the process exits normally (SCCMIX_KEEP_TEST_DIR=1 keeps it).
inline const std::string& tempDir() {
  struct Owner {
    std::string dir;
    pid_t pid = ::getpid();
    ~Owner() {
      const char* keep = std::getenv("SCCMIX_KEEP_TEST_DIR");
      if (pid == ::getpid() && !(keep && *keep == '1') &&
          dir.rfind("/sccmix_test_") != std::string::npos) {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
      }
    }
  };
  static const Owner owner{[] {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/sccmix_test_XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    return ::mkdtemp(buf.data()) ? std::string(buf.data()) : std::string("/tmp");
  }()};
  return owner.dir;
}

/// The database every run uses unless told otherwise.
inline std::string defaultTestDb() {
  return tempDir() + "/cli.db";
}

/// Quotes a word for /bin/sh.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `sccmix args...` with SCCMIX_DATA_DIR=<source data> and
/// SCCMIX_DB=`db` (default: defaultTestDb()); `stdin_text` is fed on stdin.
inline CliResult runSccmixWith(const std::vector<std::string>& args, const std::string& db,
                               const std::string& stdin_text = "") {
  static int counter = 0;
  const std::string stem =
      tempDir() + "/run" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string err_path = stem + ".err";
  const std::string in_path = stem + ".in";
  {
    std::ofstream in(in_path, std::ios::binary);
    in << stdin_text;
  }
  std::string cmd = "SCCMIX_DATA_DIR=" + shellQuote(SCCMIX_DATA_DIR) +
                    " SCCMIX_DB=" + shellQuote(db) + " " + shellQuote(SCCMIX_EXE);
  for (const auto& a : args) cmd += " " + shellQuote(a);
  cmd += " <" + shellQuote(in_path) + " 2>" + shellQuote(err_path);

  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) {
    r.err = "popen failed";
    return r;
  }
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  if (status == -1)
    r.exit_code = -1;
  else if (WIFEXITED(status))
    r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.exit_code = 128 + WTERMSIG(status);
  r.err = readWholeFile(err_path);
  std::remove(err_path.c_str());
  std::remove(in_path.c_str());
  return r;
}

/// Runs a /bin/sh script in which $SCCMIX stands for the executable, with the source data and
/// the database `db` in its environment; stdout and stderr are captured.
inline CliResult runShell(const std::string& script, const std::string& db) {
  static int counter = 0;
  const std::string err = tempDir() + "/shell" + std::to_string(counter++) + ".err";
  const std::string cmd = "SCCMIX_DATA_DIR=" + shellQuote(SCCMIX_DATA_DIR) +
                          " SCCMIX_DB=" + shellQuote(db) + " SCCMIX=" + shellQuote(SCCMIX_EXE) +
                          " sh -c " + shellQuote(script) + " 2>" + shellQuote(err);
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = readWholeFile(err);
  std::remove(err.c_str());
  return r;
}

/// Runs `sccmix args...` on the source data with the per-process test database.
/// The name a prediction from the default flow-time source carries: the tables that
/// data/tables/defaults.json names, joined by "+" (e.g. "engine_mix4+engine_grid").
inline std::string defaultFlowTables() {
  const std::string text = readWholeFile(std::string(SCCMIX_DATA_DIR) + "/tables/defaults.json");
  const auto open = text.find('[', text.find("\"tables\""));
  const auto close = text.find(']', open);
  std::string names, list = text.substr(open + 1, close - open - 1);
  for (std::size_t q = list.find('"'); q != std::string::npos; q = list.find('"', q)) {
    const std::size_t end = list.find('"', q + 1);
    names += (names.empty() ? "" : "+") + list.substr(q + 1, end - q - 1);
    q = end + 1;
  }
  return names;
}

inline CliResult runSccmix(const std::vector<std::string>& args) {
  return runSccmixWith(args, defaultTestDb());
}

}  // namespace sccmix_test

// The brief names it without a namespace.
using sccmix_test::CliResult;
using sccmix_test::runSccmix;
using sccmix_test::runSccmixWith;
