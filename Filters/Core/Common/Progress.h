/**
 * @file Progress.h
 * @brief How VTK-free algorithms report progress: a callback the VTK filter forwards to UpdateProgress.
 */
#ifndef PolycubeHex_Progress_h
#define PolycubeHex_Progress_h

#include <functional>

namespace polycubehex
{

/// Called with a fraction in [0, 1] of the algorithm's work; may be empty.
using ProgressCallback = std::function<void(double)>;

inline void ReportProgress(const ProgressCallback& callback, double fraction)
{
  if (callback)
  {
    callback(fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction));
  }
}

} // namespace polycubehex

#endif
