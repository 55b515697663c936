// Test runner. With QC_FPE=1 in the environment, floating-point exceptions (divide by zero,
// invalid, overflow) trap, so that a NaN born in project code stops the test where it starts.
#include <fenv.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  const char* fpe = std::getenv("QC_FPE");
  if (fpe && std::strcmp(fpe, "1") == 0) feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
