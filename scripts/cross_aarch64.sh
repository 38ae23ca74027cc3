#!/usr/bin/env bash
# Compiles and links lib/ and every app (the `apps` target: forehand and the executables it
# launches) for aarch64 with Debian's g++-aarch64-linux-gnu, into build-aarch64/ (never build/),
# and checks with `file` that each executable is "ARM aarch64". Tests and benchmarks are not
# cross-built. The dependencies come from Debian's own arm64 packages (the same versions as the
# host's), unpacked into build-aarch64/sysroot: several of them (liblcm-dev, liblcm1,
# libyaml-cpp-dev, libgeographiclib-dev) are not Multi-Arch: same, so they cannot be installed
# beside the amd64 ones; `apt-get download` + `dpkg-deb -x` needs only the arm64 package lists.
#   scripts/cross_aarch64.sh            fetch (once), configure, build, check
#   scripts/cross_aarch64.sh --fresh    the same from an empty build folder (the sysroot is kept)
#   scripts/cross_aarch64.sh TARGET...  only these targets (e.g. forehand_core)
# Needs root (or sudo) once, to register the arm64 architecture with dpkg for its package lists.
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=build-aarch64
SYSROOT=$PWD/$OUT/sysroot
fresh=0
targets=()
for a in "$@"; do
  case "$a" in
    --fresh) fresh=1 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    -*) echo "cross_aarch64.sh: unknown option $a (see --help)" >&2; exit 2 ;;
    *) targets+=("$a") ;;
  esac
done
((${#targets[@]})) || targets=(apps)

command -v aarch64-linux-gnu-g++ >/dev/null || {
  echo "cross_aarch64.sh: aarch64-linux-gnu-g++ missing: scripts/setup.sh installs g++-aarch64-linux-gnu" >&2; exit 1; }

# The arm64 packages of every dependency (arch-specific), the architecture-independent header-only
# ones, and the shared libraries those link against at run time (for the linker's -rpath-link);
# libc, libstdc++ and libgcc come with the cross compiler.
ARM64=(liblcm-dev liblcm1 libyaml-cpp-dev libyaml-cpp0.7 cyclonedds-dev libddsc0debian libcycloneddsidl0
       libgeographiclib-dev libgeographiclib23 libboost1.74-dev
       libglib2.0-0 libffi8 libmount1 libblkid1 libpcre2-8-0 libselinux1 zlib1g libssl3
       libiceoryx-binding-c2 libiceoryx-hoofs2 libiceoryx-platform2 libiceoryx-posh2 libacl1)
ALL=(libeigen3-dev nlohmann-json3-dev libcli11-dev)
want="${ARM64[*]} | ${ALL[*]}"
if [ "$(cat "$SYSROOT/.packages" 2>/dev/null)" != "$want" ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    echo "cross_aarch64.sh: registering the arm64 architecture with dpkg (package lists only; nothing arm64 is installed)"
    $SUDO dpkg --add-architecture arm64
    $SUDO apt-get update -qq
  fi
  debs=$PWD/$OUT/debs
  rm -rf "$debs" "$SYSROOT"
  mkdir -p "$debs" "$SYSROOT"
  # As root apt would drop to its _apt user, which may not write here.
  sandbox=()
  [ "$(id -u)" -ne 0 ] || sandbox=(-o APT::Sandbox::User=root)
  (cd "$debs" && apt-get download -qq "${sandbox[@]}" "${ARM64[@]/%/:arm64}" "${ALL[@]}" >/dev/null) || {
    echo "cross_aarch64.sh: apt-get download failed (stale package lists? try: apt-get update)" >&2; exit 1; }
  for d in "$debs"/*.deb; do dpkg-deb -x "$d" "$SYSROOT"; done
  rm -rf "$debs"
  echo "$want" > "$SYSROOT/.packages"
  echo "cross_aarch64.sh: unpacked ${#ARM64[@]} arm64 and ${#ALL[@]} architecture-independent packages into $OUT/sysroot"
fi

if ((fresh)); then
  find "$OUT" -mindepth 1 -maxdepth 1 ! -name sysroot -exec rm -rf {} +
fi
export FOREHAND_AARCH64_SYSROOT=$SYSROOT
# ccache when there is one (a second run recompiles nothing that did not change).
launcher=()
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$OUT" -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-toolchain.cmake -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DFOREHAND_WERROR=ON -DBUILD_TESTING=OFF -DFOREHAND_BENCH=OFF "${launcher[@]}" >/dev/null
build_args=()
for t in "${targets[@]}"; do build_args+=(--target "$t"); done
cmake --build "$OUT" -j2 "${build_args[@]}"

# Every executable built must be an aarch64 one.
shopt -s nullglob
checked=0
for f in "$OUT"/bin/*; do
  desc=$(file -b "$f")
  case "$desc" in
    *"ARM aarch64"*) checked=$((checked + 1)) ;;
    *) echo "cross_aarch64.sh: $f is not an aarch64 executable: $desc" >&2; exit 1 ;;
  esac
done
if [[ " ${targets[*]} " == *" apps "* ]] && ((checked == 0)); then
  echo "cross_aarch64.sh: no executables in $OUT/bin" >&2; exit 1
fi
echo "cross_aarch64.sh: $checked executables are ARM aarch64 ($(file -b "$OUT/bin/forehand" 2>/dev/null | cut -d, -f1-2 || true))"
