#include "mfMBOStep.h"

namespace mf {
double mboLevelFraction(int steps,
                        double fieldChange,
                        double energyChange,
                        const FrameOptimizerOptions& opt)
{
  double f = static_cast<double>(steps) / opt.maxIterations;
  const double tol = opt.relativeTolerance;
  if (tol > 0 && opt.tauExp > 0) {
    // The field test passes at the next step's start once fieldChange <= tol; the energy change
    // was just tested and failed (> tol), so it only predicts.
    if (fieldChange <= tol)
      return 1;
    f = std::max(f, std::pow(tol / fieldChange, 1 / opt.tauExp));
    if (energyChange > 0)
      f = std::max(f, std::pow(tol / energyChange, 1 / opt.tauExp));
  }
  return std::min(f, 1.0);
}
} // namespace mf
