#!/usr/bin/env bash
# Installs what rtire's build needs on Debian 12, only what is missing. Uses sudo when not root.
# Usage: tools/setup-debian.sh [host|all]   (host: native build only; all: + aarch64 cross, qemu)
set -euo pipefail
want=${1:-all}
# libclang-rt-14-dev: Clang 14's ASan/UBSan runtimes and libFuzzer (the asan preset).
pkgs=(cmake ninja-build g++ clang libclang-rt-14-dev libeigen3-dev googletest libgtest-dev libgmock-dev
      libbenchmark-dev pkg-config python3 libcli11-dev libtinyxml2-dev)
if [ "$want" = all ]; then
  pkgs+=(g++-aarch64-linux-gnu qemu-user valgrind)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all build dependencies present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
