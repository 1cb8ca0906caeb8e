# Shared by scripts/demo.sh and scripts/test.sh: install missing Debian packages, configure, build.
# Idempotent: with everything installed and built, it checks and returns in seconds.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Debian 12 / Ubuntu 24.04 package names.
PACKAGES=(
    g++ cmake ninja-build pkg-config ccache
    libopenimageio-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libmeshoptimizer-dev
    libegl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev libglfw3-dev
    libgtest-dev libgmock-dev libbenchmark-dev libimgui-dev libcli11-dev
    xvfb xauth python3 imagemagick libmagickcore-6.q16-6-extra # EXR for the bad-input tests
    libgdal-dev gdal-bin
    nodejs $(command -v npm >/dev/null || echo npm) # glTF-Validator; NodeSource nodejs bundles npm
    chromium # cesium-tiles: CesiumJS loads the tiled exports in headless Chromium
)

ensure_packages() {
    local missing=()
    for p in "${PACKAGES[@]}" "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if ((${#missing[@]} == 0)); then
        return 0
    fi
    echo "Installing Debian packages: ${missing[*]}"
    local sudo=()
    if [[ $(id -u) -ne 0 ]]; then
        sudo=(sudo)
    fi
    "${sudo[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# configure_and_build PRESET [targets...]
configure_and_build() {
    local preset=$1
    shift
    cd "$ROOT"
    if [[ ! -f build/$preset/build.ninja ]]; then
        cmake --preset "$preset" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
    fi
    if (($# > 0)); then
        cmake --build --preset "$preset" --target "$@"
    else
        cmake --build --preset "$preset"
    fi
}
