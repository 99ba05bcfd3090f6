#include "apps/Signals.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <set>
#include <thread>

namespace slosh::app {

namespace {

std::mutex& cleanup_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& cleanup_paths() {
  static std::set<std::string> s;
  return s;
}
std::mutex& handler_mutex() {
  static std::mutex m;
  return m;
}
std::function<std::string(int)>& handler() {
  static std::function<std::string(int)> h;
  return h;
}
std::function<std::string()>& report() {
  static std::function<std::string()> r;
  return r;
}

std::atomic<int> g_signal{0};
std::atomic<bool> g_stop{false};
std::thread::id g_watcher_id;
std::thread g_watcher;
sigset_t g_old_mask;
std::string g_command;

sigset_t interrupt_set() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  return s;
}

const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

[[noreturn]] void handle(int sig) {
  g_signal = sig;
  std::string kept;
  {
    std::lock_guard<std::mutex> lock(handler_mutex());
    if (report()) {
      const std::string r = report()();
      std::fputs(r.c_str(), stderr);
      std::fflush(stderr);
    }
    if (handler()) {
      try {
        kept = handler()(sig);
      } catch (const std::exception& e) {
        kept = std::string("no partial result (") + e.what() + ")";
      }
    }
  }
  std::lock_guard<std::recursive_mutex> publishing(publish_mutex());  // a set being published completes first
  {
    std::lock_guard<std::mutex> lock(cleanup_mutex());
    for (const std::string& p : cleanup_paths()) {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
    cleanup_paths().clear();
  }
  std::fprintf(stderr, "slosh %s: interrupted by %s: temporary files removed, the previous result files unchanged%s%s\n",
               g_command.c_str(), signal_name(sig), kept.empty() ? "" : "; ", kept.c_str());
  std::fflush(stderr);
  _exit(128 + sig);
}

}  // namespace

void add_cleanup(const std::string& path) {
  if (g_signal && std::this_thread::get_id() != g_watcher_id)
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // the process is ending
  std::lock_guard<std::mutex> lock(cleanup_mutex());
  cleanup_paths().insert(path);
}

void remove_cleanup(const std::string& path) {
  std::lock_guard<std::mutex> lock(cleanup_mutex());
  cleanup_paths().erase(path);
}

std::recursive_mutex& publish_mutex() {
  static std::recursive_mutex m;
  return m;
}

int interrupt_signal() { return g_signal; }

InterruptGuard::InterruptGuard(std::string command) {
  g_command = std::move(command);
  const sigset_t s = interrupt_set();
  pthread_sigmask(SIG_BLOCK, &s, &g_old_mask);  // threads started from now on inherit it
  g_stop = false;
  g_watcher = std::thread([] {
    const sigset_t set = interrupt_set();
    while (!g_stop) {
      timespec wait{0, 50 * 1000 * 1000};
      const int sig = sigtimedwait(&set, nullptr, &wait);
      if (sig > 0) handle(sig);
    }
  });
  g_watcher_id = g_watcher.get_id();
}

InterruptGuard::~InterruptGuard() {
  g_stop = true;
  if (g_watcher.joinable()) g_watcher.join();  // never returns while a signal is being handled
  on_interrupt({});
  const sigset_t set = interrupt_set();
  timespec now{0, 0};
  g_watcher_id = std::this_thread::get_id();
  const int sig = sigtimedwait(&set, nullptr, &now);
  if (sig > 0) handle(sig);
  pthread_sigmask(SIG_SETMASK, &g_old_mask, nullptr);
}

void set_interrupt_report(std::function<std::string()> r) {
  std::lock_guard<std::mutex> lock(handler_mutex());
  report() = std::move(r);
}

void InterruptGuard::on_interrupt(std::function<std::string(int)> h) {
  std::lock_guard<std::mutex> lock(handler_mutex());
  handler() = std::move(h);
}

}  // namespace slosh::app
