#include "sweep/labels/label_server.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>
#include <thread>

#include <httplib.h>

#include "cli/command.hpp"
#include "input/input_error.hpp"
#include "input/json_parse.hpp"
#include "input/one_line.hpp"
#include "sweep/labels/labels.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A label request is a few hundred bytes; anything far larger is not one.
constexpr std::size_t kMaxBodyBytes = 64 * 1024;

void refuse(httplib::Response& res, const std::string& why) {
  res.status = 400;
  res.set_content(one_line(why) + "\n", "text/plain; charset=utf-8");
}

}  // namespace

int serve_labels(const LabelServerOptions& opt) {
  if (opt.port < 0 || opt.port > 65535) throw InputError("--port: must be in 0..65535");
  if (!fs::exists(opt.db)) throw InputError("--db: no database '" + opt.db.string() + "'");
  if (!fs::exists(opt.page / "index.html"))
    throw InputError("--page: " + opt.page.string() +
                     " holds no labelling page (index.html); write one with amoeba report "
                     "--label");
  // Read-write opening adds the labels table to a database of an earlier build.
  Store store(opt.db, Database::Mode::ReadWrite);
  std::mutex db_mutex;  // one connection, requests on several threads

  httplib::Server server;
  server.set_payload_max_length(kMaxBodyBytes);
  if (!server.set_mount_point("/", opt.page.string()))
    throw InputError("--page: cannot serve " + opt.page.string());
  server.Post("/labels", [&](const httplib::Request& req, httplib::Response& res) {
    // Only JSON: a cross-site form cannot send it without a preflight, which is never
    // answered, so another web page open in the browser cannot write labels.
    if (req.get_header_value("Content-Type").rfind("application/json", 0) != 0)
      return refuse(res, "Content-Type: must be application/json");
    try {
      Label label = label_from_json(parse_json(req.body));
      const std::lock_guard lock(db_mutex);
      label = add_label(store, std::move(label));
      res.set_content(json{{"point_id", label.point_id},
                           {"class", label.motility_class},
                           {"shape", label.shape},
                           {"labeller", label.labeller},
                           {"labelled_at", label.labelled_at}}
                          .dump(),
                      "application/json");
    } catch (const JsonError& e) {
      refuse(res, std::string("body: must be a JSON object (") + e.what() + ")");
    } catch (const InputError& e) {
      refuse(res, e.what());
    } catch (const std::exception& e) {
      res.status = 500;
      res.set_content(one_line(e.what()) + "\n", "text/plain; charset=utf-8");
    }
  });

  const int port = opt.port == 0 ? server.bind_to_any_port("127.0.0.1")
                                 : (server.bind_to_port("127.0.0.1", opt.port) ? opt.port : -1);
  if (port < 0)
    throw InputError("--port: cannot listen on 127.0.0.1:" + std::to_string(opt.port) +
                     " (in use?)");

  // SIGINT and SIGTERM end the server cleanly: a thread waits for them (blocked everywhere
  // else), since stop() is not safe inside a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::thread stopper([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server.stop();
  });
  std::printf("serving http://127.0.0.1:%d/ (labels into %s)\n", port, opt.db.c_str());
  std::fflush(stdout);
  const bool clean = server.listen_after_bind();
  if (!clean) kill(getpid(), SIGTERM);  // the stopper waits for a signal in any case
  stopper.join();
  return clean ? kExitOk : kExitFailure;
}

}  // namespace amoeba::sweep
