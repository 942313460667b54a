// cpsdrive::cli progress line for long subcommands: "<what> 1200/5000 (24%), 3150/s, ETA 1.2 s", printed
// to stderr at most every `period` (and always for the last item), flushed so logs and pipes see it.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>

namespace cpsdrive::cli {

class progress_line {
 public:
  progress_line(std::string what, std::string unit,
                std::chrono::milliseconds period = std::chrono::seconds(1))
      : what_(std::move(what)),
        unit_(std::move(unit)),
        period_(period),
        start_(clock::now()),
        last_(start_) {}

  void update(std::int64_t done, std::int64_t total) {
    const auto now = clock::now();
    if (done < total && now - last_ < period_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    std::cerr << what_ << " " << done << "/" << total << " " << unit_ << " ("
              << (total > 0 ? 100 * done / total : 100) << "%), " << static_cast<std::int64_t>(rate)
              << "/s, ETA " << std::round(eta * 10.0) / 10.0 << " s" << std::endl;
  }

 private:
  using clock = std::chrono::steady_clock;
  std::string what_;
  std::string unit_;
  std::chrono::milliseconds period_;
  clock::time_point start_;
  clock::time_point last_;
};

}  // namespace cpsdrive::cli
