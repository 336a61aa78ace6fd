#!/usr/bin/env bash
# PolycubeHex set-up on Debian 12, as root, from the root of a clone:
#   ./setup.sh run    install, build both trees, run the main job on an embedded model (Data/parabola.vtp)
#   ./setup.sh test   install, build both trees, run every test of both flavours under one Xvfb
#   ./setup.sh build  install and build only
#   ./setup.sh asan [quick]
#                     install, build build/asan (the VTK tree's C++ under AddressSanitizer and
#                     UndefinedBehaviorSanitizer) and run its core and filter tests but the rendering ones; any
#                     report fails a test. quick (CI): without the tests labelled long either
# Build trees: build/vtk (system VTK 9.1: library, Python package, command, tests) and build/paraview
# (ParaView 5.11 plugin and its pvbatch tests).
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake g++ make
  libvtk9-dev python3-vtk9 python3-numpy python3-meshio python3-matplotlib libeigen3-dev libspectra-dev libcgal-dev
  calculix-ccx gmsh
  paraview paraview-dev
  xvfb xauth libgl1-mesa-dri
)

install_dependencies() {
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${PACKAGES[@]}" > build/install.log 2>&1 || { cat build/install.log; exit 1; }
  # ParaView's Python modules (for pvbatch and for the plugin's package configuration). python3-paraview
  # conflicts with python3-vtk9, so it is unpacked into the build folder instead of installed.
  if [ ! -d /usr/lib/python3/dist-packages/paraview/modules ] && [ ! -d build/python3-paraview/usr ]; then
    mkdir -p build/python3-paraview
    (cd build/python3-paraview && apt-get download -qq python3-paraview 2> /dev/null && dpkg -x python3-paraview_*.deb .) ||
      { echo "setup.sh: could not download and unpack python3-paraview into build/python3-paraview" >&2; exit 1; }
  fi
}

build() {
  cmake --preset vtk > build/configure-vtk.log || { cat build/configure-vtk.log; exit 1; }
  cmake --build --preset vtk
  cmake --preset paraview > build/configure-paraview.log || { cat build/configure-paraview.log; exit 1; }
  cmake --build --preset paraview
}

run_main_job() {
  mkdir -p build/out
  build/vtk/bin/polycubehex Data/parabola.vtp -o build/out/parabola.vtu --report build/out/parabola.json
  echo "Outputs: build/out/parabola.vtu (the hex mesh, cell data ScaledJacobian),"
  echo "         build/out/parabola.json (the report: stages, seconds, quality)."
  echo "ParaView plugin: build/paraview/lib/paraview-5.11/plugins/PolycubeHex/PolycubeHex.so"
}

run_tests() {
  local log=build/test.log
  # One X server for every rendering test; -noreset keeps it alive between clients (pvbatch otherwise
  # loses its connection now and then).
  set +e
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" bash -c \
    'ctest --test-dir build/vtk --output-on-failure; ctest --test-dir build/paraview --output-on-failure' \
    2>&1 | tee "$log"
  set -e
  local passed=0 failed=0 line
  while read -r line; do
    # "100% tests passed, 0 tests failed out of 9"
    local fails total
    fails=$(sed -E 's/.*, ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<< "$line")
    total=$(sed -E 's/.*, ([0-9]+) tests? failed out of ([0-9]+).*/\2/' <<< "$line")
    failed=$((failed + fails))
    passed=$((passed + total - fails))
  done < <(grep -E "tests passed, [0-9]+ tests? failed out of" "$log")
  local runs
  runs=$(grep -cE "tests passed, [0-9]+ tests? failed out of" "$log" || true)
  if [ "$runs" -ne 2 ]; then
    echo "a test run did not complete ($runs of 2 summaries)"
    failed=$((failed + 1))
  fi
  echo "PolycubeHex: $passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

run_sanitized_tests() {
  local excluded=rendering
  [ "${1:-}" = quick ] && excluded="rendering|long"
  cmake --preset asan > build/configure-asan.log || { cat build/configure-asan.log; exit 1; }
  cmake --build --preset asan
  # The C++ tests only (no Python in this tree), but the consumer project's build.
  ctest --preset asan -R '^(Core|Filters)\.' -E FindPackageConsumer -LE "$excluded"
}

mkdir -p build
case "${1:-}" in
  run) install_dependencies; build; run_main_job ;;
  test) install_dependencies; build; run_tests ;;
  build) install_dependencies; build ;;
  asan) install_dependencies; run_sanitized_tests "${2:-}" ;;
  *) echo "usage: $0 run|test|build|asan [quick]" >&2; exit 2 ;;
esac
