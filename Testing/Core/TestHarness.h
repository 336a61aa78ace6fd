// A minimal test harness for the VTK-free core: each test program is one ctest test; CHECK reports the
// expression, the file and line, and the measured values, and the program exits non-zero if any failed.
#ifndef PolycubeHex_TestHarness_h
#define PolycubeHex_TestHarness_h

#include <cmath>
#include <iostream>

namespace testharness
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}
inline int Finish(const char* name)
{
  if (Failures() == 0)
  {
    std::cout << name << ": all checks passed\n";
    return 0;
  }
  std::cout << name << ": " << Failures() << " check(s) failed\n";
  return 1;
}
} // namespace testharness

#define CHECK(condition)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cout << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #condition "\n";              \
      ++testharness::Failures();                                                                   \
    }                                                                                              \
  } while (false)

#define CHECK_EQUAL(actual, expected)                                                              \
  do                                                                                               \
  {                                                                                                \
    const auto actualValue = (actual);                                                             \
    const auto expectedValue = (expected);                                                         \
    if (!(actualValue == expectedValue))                                                           \
    {                                                                                              \
      std::cout << __FILE__ << ":" << __LINE__ << ": CHECK_EQUAL failed: " #actual " = "           \
                << actualValue << ", expected " << expectedValue << "\n";                         \
      ++testharness::Failures();                                                                   \
    }                                                                                              \
  } while (false)

#define CHECK_NEAR(actual, expected, tolerance)                                                    \
  do                                                                                               \
  {                                                                                                \
    const double actualValue = (actual);                                                           \
    const double expectedValue = (expected);                                                       \
    if (!(std::fabs(actualValue - expectedValue) <= (tolerance)))                                  \
    {                                                                                              \
      std::cout << __FILE__ << ":" << __LINE__ << ": CHECK_NEAR failed: " #actual " = "            \
                << actualValue << ", expected " << expectedValue << " +- " << (tolerance) << "\n"; \
      ++testharness::Failures();                                                                   \
    }                                                                                              \
  } while (false)

#endif
