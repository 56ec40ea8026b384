// The system headers every C++ check includes first, precompiled once per
// test run (g++ -x c++-header): Microsoft's DirectX-Headers for Linux
// (Debian's directx-headers-dev) and the standard library.
#include <wsl/winadapter.h>
#include <wsl/wrladapter.h>
#include <directx/d3d12.h>
#include <directx/d3dx12.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>
