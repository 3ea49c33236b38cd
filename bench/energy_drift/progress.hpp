// The progress line of a long benchmark run.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace energy_drift {

/// A progress line on stderr: rewritten in place on a terminal, one line per update otherwise.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  void Update(const std::string& what) {
    ++done_;
    const double elapsed = Seconds();
    const double eta = done_ ? elapsed / double(done_) * double(total_ - done_) : 0.0;
    std::ostringstream line;
    line << "[" << std::setw(3) << done_ << "/" << total_ << "] " << std::fixed
         << std::setprecision(1) << elapsed << " s, ~" << eta << " s left  " << what;
    if (tty_) {
      std::cerr << "\r\033[K" << line.str() << std::flush;
    } else if (Seconds() - lastPrinted_ > 2.0 || done_ == total_) {
      std::cerr << line.str() << "\n";
      lastPrinted_ = Seconds();
    }
  }
  void Finish() {
    if (tty_) std::cerr << "\n";
  }
  /// Wall time since the start [s].
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::size_t total_, done_ = 0;
  bool tty_;
  double lastPrinted_ = -10.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace energy_drift
