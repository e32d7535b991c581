// A program with one deliberate error per case, for tests/sanitize: each must be caught.
#include <CL/cl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace {

// volatile keeps the optimiser from seeing (and removing or folding) what each case does.
volatile int sink = 0;

int HeapOverflow() {
  int* values = new int[4];
  volatile int index = 4;
  sink = values[index];  // one past the end
  delete[] values;
  return 0;
}

int SignedOverflow() {
  volatile int big = std::numeric_limits<int>::max();
  sink = big + 1;
  return 0;
}

int Leak() {
  int* lost = new int[16];
  lost[0] = 1;
  sink = lost[0];
  lost = nullptr;  // nothing frees it
  return 0;
}

// Builds a kernel on PoCL and exits: must pass (what PoCL and LLVM keep until exit is covered by the
// leak suppressions of cmake/sanitize/sanitizer_defaults.cpp).
int PoclProgram() {
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
  if (clGetPlatformIDs(1, &platform, nullptr) != CL_SUCCESS ||
      clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) != CL_SUCCESS) {
    std::fprintf(stderr, "no OpenCL device\n");
    return 1;
  }
  cl_int status = CL_SUCCESS;
  cl_context context = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &status);
  const char* source = "kernel void twice(global float* v) { v[get_global_id(0)] *= 2.0f; }";
  cl_program program = clCreateProgramWithSource(context, 1, &source, nullptr, &status);
  status = clBuildProgram(program, 1, &device, "", nullptr, nullptr);
  clReleaseProgram(program);
  clReleaseContext(context);
  if (status != CL_SUCCESS) std::fprintf(stderr, "build failed: %d\n", status);
  return status == CL_SUCCESS ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* what = argc > 1 ? argv[1] : "";
  if (std::strcmp(what, "overflow") == 0) return HeapOverflow();
  if (std::strcmp(what, "undefined") == 0) return SignedOverflow();
  if (std::strcmp(what, "leak") == 0) return Leak();
  if (std::strcmp(what, "pocl") == 0) return PoclProgram();
  std::fprintf(stderr, "usage: sanitizer_canary overflow|undefined|leak|pocl\n");
  return 2;
}
