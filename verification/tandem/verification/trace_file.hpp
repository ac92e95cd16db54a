// The per-tick CSV of one run's storage account (tandem-verify --run K --trace F), written
// through a temporary file and renamed when the run ends: no half-written trace.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tandem/verification/storage_check.hpp"

namespace tandem::verification {

class TraceFile {
 public:
  explicit TraceFile(const std::string& path) : path_(path), partial_(path + ".partial") {
    if (path.empty()) return;
    out_.open(partial_);
    if (!out_) throw std::runtime_error(partial_ + ": cannot write");
    out_
        << "t,storage,kinetic,potential,psi,supplied,excess,allowance,cumulative_excess,cumulative_allowance,"
           "zeta,alpha_h,status\n";
  }
  void row(double t, const StorageSample& s, const IntervalResult& r, double zeta, double alpha,
           std::uint32_t status) {
    if (!out_.is_open()) return;
    out_ << t << ',' << s.storage() << ',' << s.kinetic << ',' << s.potential << ',' << s.psi << ','
         << s.supplied << ',' << r.excess << ',' << r.allowance << ',' << r.cumulative_excess << ','
         << r.cumulative_allowance << ',' << zeta << ',' << alpha << ',' << status << '\n';
  }
  void finish() {
    if (!out_.is_open()) return;
    out_.close();
    std::filesystem::rename(partial_, path_);
  }

 private:
  std::string path_, partial_;
  std::ofstream out_;
};

}  // namespace tandem::verification
