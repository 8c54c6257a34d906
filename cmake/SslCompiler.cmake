# Compiler settings for the project's own targets (dependencies keep their own flags).

find_program(SSL_CCACHE ccache)
if(SSL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SSL_CCACHE})
endif()

add_library(ssl_compile_options INTERFACE)
target_compile_options(ssl_compile_options INTERFACE -Wall -Wextra -Werror -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
target_compile_options(ssl_compile_options INTERFACE $<$<CONFIG:Release>:-O2>)

# The x86-64-v3 baseline (AVX2/FMA) is what the numeric kernels are written for; refuse it
# up front on a machine that cannot run it instead of failing later with SIGILL.
if(SSL_ARCH)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=${SSL_ARCH}")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
    SSL_HOST_RUNS_${SSL_ARCH})
  unset(CMAKE_REQUIRED_FLAGS)
  if(SSL_HOST_RUNS_${SSL_ARCH})
    # Global, not per target: Eigen's types change layout and vectorisation with the ISA, so
    # every translation unit that includes Eigen (libraries, tests, benchmarks, tools) must be
    # compiled for the same one, or objects disagree about each other's memory.
    add_compile_options(-march=${SSL_ARCH})
  else()
    message(WARNING "This host cannot run -march=${SSL_ARCH} code; building for the compiler default")
  endif()
endif()

if(SSL_SANITIZE)
  set(_ssl_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(ssl_compile_options INTERFACE ${_ssl_san})
  target_link_options(ssl_compile_options INTERFACE ${_ssl_san})
endif()
