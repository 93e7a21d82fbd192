#!/usr/bin/env bash
# Installs every Debian 12 package that Skylink needs to build, test, benchmark and plot.
# Idempotent: packages already present are left as they are. Run as root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # model library
  libeigen3-dev libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  # DDS
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # DDS Security: the PKI (scripts/make-pki.sh) and the checks of its files at start
  openssl libssl-dev
  # tests and benchmarks
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  # plots
  gnuplot-nox
  # skylink-monitor's web page (civetweb comes with prometheus-cpp) and its browser test;
  # the service's /metrics and systemd notifications
  prometheus-cpp-dev libcivetweb-dev chromium libsystemd-dev
  # multi-host tests (network namespaces) and process accounting
  iproute2 procps
)

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: run as root (it calls apt-get install)" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
