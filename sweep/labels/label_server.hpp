#pragma once
// `amoeba labels serve`: the labelling page (written by `amoeba report --label`) over HTTP on
// 127.0.0.1 only, and POST /labels, which writes one label per request into the database's
// labels table. A static page cannot write SQLite itself, hence the server.
#include <filesystem>
#include <string>

namespace amoeba::sweep {

struct LabelServerOptions {
  std::filesystem::path db;
  std::filesystem::path page;  // the folder `amoeba report --label` wrote (index.html inside)
  int port = 8117;             // 0: any free port
};

// Prints "serving http://127.0.0.1:PORT/" on stdout once listening; runs until SIGINT or
// SIGTERM, then returns kExitOk. Throws InputError for a database, page or port it cannot use.
int serve_labels(const LabelServerOptions& options);

}  // namespace amoeba::sweep
