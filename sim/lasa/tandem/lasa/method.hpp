// The benchmark's methods: the baselines SEDS and LPV-DS (with its EM-GMM and its PC-GMM
// mixture) and the project's field on three choices of demonstration. Each has one display
// name, the one reports, CSV files and figures show.
#pragma once

namespace tandem::lasa {

enum class Method { kSeds, kLpvDs, kLpvDsPcGmm, kVpfMean, kVpfBestSingle, kVpfCrossValidated };

constexpr Method kBaselines[] = {Method::kSeds, Method::kLpvDs, Method::kLpvDsPcGmm};
constexpr Method kVpfs[] = {Method::kVpfMean, Method::kVpfBestSingle, Method::kVpfCrossValidated};

constexpr const char* methodName(Method m) {
  switch (m) {
    case Method::kSeds:
      return "SEDS";
    case Method::kLpvDs:
      return "LPV-DS";
    case Method::kLpvDsPcGmm:
      return "LPV-DS (PC-GMM)";
    case Method::kVpfMean:
      return "VPF (mean)";
    case Method::kVpfBestSingle:
      return "VPF (best single)";
    case Method::kVpfCrossValidated:
      return "VPF (cross-validated mean)";
  }
  return "?";
}

}  // namespace tandem::lasa
