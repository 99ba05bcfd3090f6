#pragma once
// SIGINT and SIGTERM during a command (issue 12): an InterruptGuard blocks
// both in every thread the command starts and waits for them on a thread of
// its own. When one arrives it calls the command's interrupt handler (e.g.
// the sweep writes the frequencies already finished as a partial result set),
// waits for a result set being published to finish, removes every registered
// temporary (ResultSet folders, the output folder's lock) and ends the
// process with 128 + the signal: 130 for SIGINT, 143 for SIGTERM. The
// previous result files are never touched.

#include <functional>
#include <mutex>
#include <string>

namespace slosh::app {

/// Paths removed (recursively) when a signal ends the command. After a signal
/// arrived, add_cleanup() from any other thread never returns (the process is
/// ending), so nothing is created that would not be removed.
void add_cleanup(const std::string& path);
void remove_cleanup(const std::string& path);

/// Held while a result set is published (renames and manifest): a signal
/// waits until the set is complete. Recursive.
std::recursive_mutex& publish_mutex();

/// Text printed first when a signal ends the command (the MPI task farm's
/// list of the tasks rank 0 never received); an empty function or text
/// prints nothing. Called on the guard's thread.
void set_interrupt_report(std::function<std::string()> report);

/// The signal that arrived (0: none yet).
int interrupt_signal();

class InterruptGuard {
 public:
  /// command: for the message ("slosh sweep: interrupted by SIGTERM ...").
  explicit InterruptGuard(std::string command);
  /// Stops waiting; a signal that arrived meanwhile ends the process now.
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// Called (on the guard's thread) when a signal arrives, before the
  /// clean-up; returns what it kept, for the message. Empty: none.
  void on_interrupt(std::function<std::string(int signal)> handler);
};

}  // namespace slosh::app
