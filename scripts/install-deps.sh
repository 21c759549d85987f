#!/usr/bin/env bash
# Installs what cdprsim needs, only what is missing: Debian packages (assumes root or sudo), then
# the report's npm packages (uPlot, inlined at build time; playwright-core for the browser tests)
# into web/node_modules from web/package-lock.json.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build g++ make pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev libboost-dev zlib1g-dev
  clang-format-14
  python3-numpy python3-scipy python3-yaml
  gnuplot-nox chromium
  clang-14 libclang-rt-14-dev llvm-14
  slurm-wlm munge
)
# Node.js from Debian only if none is installed already (e.g. a newer one from elsewhere)
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: need root or sudo for apt-get" >&2; exit 1; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm ci when web/node_modules is missing or older than the lock file
if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules ]; then
  echo "install-deps: npm ci --prefix web"
  npm ci --prefix web --no-audit --no-fund
  touch web/node_modules
fi
