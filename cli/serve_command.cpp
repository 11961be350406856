// `shadowbench serve`: the API and ingest over a results store (docs/service.md), until SIGINT or
// SIGTERM.
#include "commands.h"
#include "store_options.h"

#include "shadowbench/service/service.h"

#include <pthread.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

namespace sb::cli {

namespace {

struct ServeOptions {
  std::string store;
  service::ServiceOptions service;
  size_t maxUploadMiB = 256;
};

int serve(ServeOptions& o) {
  if (storeUri(o.store).empty()) {
    std::cerr << "error: serve: no store: give --store URI or set SHADOWBENCH_STORE\n";
    return kExitBadInput;
  }
  std::unique_ptr<store::Store> s;
  if (!openNamedStore(o.store, s)) return kExitStoreError;
  if (const char* t = std::getenv("SHADOWBENCH_TOKEN")) o.service.token = t;
  o.service.maxUploadBytes = o.maxUploadMiB << 20;
  try {
    service::Service svc(*s, o.service);
    int port = svc.bind();
    std::cout << "serving " << s->where() << " on http://" << o.service.bind << ":" << port << "/ (uploads "
              << (o.service.token.empty() ? "refused: no SHADOWBENCH_TOKEN" : "take the bearer token in SHADOWBENCH_TOKEN") << ")"
              << std::endl;
    // SIGINT and SIGTERM go to one thread that waits for them and stops the service: stop() waits
    // for serve() to end, which a handler interrupting serve()'s own thread could never see. The
    // mask is set before serve() starts httplib's workers, so they inherit it.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    std::thread waiter([&] {
      int sig = 0;
      sigwait(&signals, &sig);
      if (sig != 0) svc.stop();
    });
    svc.serve();
    // serve() also ends on its own (a listen error): wake the waiter so it can be joined.
    pthread_kill(waiter.native_handle(), SIGTERM);
    waiter.join();
    return kExitOk;
  } catch (const service::ServiceError& e) {
    std::cerr << "error: serve: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

Command addServeCommand(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* sub = app.add_subcommand("serve", "Serve the store's API and take uploads from CI runners (docs/service.md)");
  sub->add_option("--store", o->store, "A SQLite file or a postgresql:// URI (default: $SHADOWBENCH_STORE)");
  sub->add_option("--bind", o->service.bind, "Address to listen on (default 127.0.0.1; others need SHADOWBENCH_TOKEN)");
  sub->add_option("--port", o->service.port, "Port (default 8080; 0: any free one, printed)")->check(CLI::Range(0, 65535));
  sub->add_option("--max-upload-mib", o->maxUploadMiB, "Largest upload taken, MiB (default 256; larger gets 413)")->check(CLI::Range(1, 65536));
  return {sub, [o] { return serve(*o); }};
}

}  // namespace sb::cli
