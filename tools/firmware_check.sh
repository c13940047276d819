#!/usr/bin/env bash
# Compile every object of the firmware against the real ESP-IDF v5.5.5, with IDF's own CMake
# and flags, using Debian's Xtensa GCC in place of Espressif's toolchain (nothing is linked).
#
#   tools/firmware_check.sh [FIRMWARE_DIR] [NAME]
#
# FIRMWARE_DIR defaults to firmware/; NAME (default "firmware") names the build folder
# build/idf/NAME. The ESP-IDF bundle comes from $ESP_IDF_BUNDLE, by default
# ../shared/esp-idf/esp-idf-v5.5.5-subset.tar.xz beside the checkout. Everything it unpacks,
# installs into a venv or generates lives under build/idf/ of the checkout.
# Exit codes: 0 compiled, 1 a compile error, 2 set-up failed, 3 no bundle (skipped).
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
FW="$(cd "${1:-$ROOT/firmware}" && pwd)"
NAME="${2:-firmware}"
BUNDLE="${ESP_IDF_BUNDLE:-$ROOT/../shared/esp-idf/esp-idf-v5.5.5-subset.tar.xz}"
WORK="$ROOT/build/idf"
SDK="$WORK/sdk"
SYSROOT="$WORK/sysroot"
TOOLBIN="$WORK/toolchain/bin"
VENV="$WORK/venv"
OUT="$WORK/$NAME"
APT_PKGS=(gcc-xtensa-lx106 libnewlib-dev ninja-build cmake xz-utils python3-venv)

say() { echo "firmware-check: $*"; }
die() { say "$*" >&2; exit 2; }

if [ ! -f "$BUNDLE" ]; then
    say "SKIPPED: no ESP-IDF bundle at $BUNDLE (CI has ../shared/esp-idf; see firmware/README.md)"
    exit 3
fi

install_packages() {
    local missing=()
    for p in "${APT_PKGS[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
    [ ${#missing[@]} -eq 0 ] && return 0
    say "installing ${missing[*]}"
    local sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" \
        >/dev/null || die "apt-get install ${missing[*]} failed"
}

unpack_sdk() {
    local stamp="$SDK/.unpacked"
    [ -f "$stamp" ] && [ "$stamp" -nt "$BUNDLE" ] && return 0
    say "unpacking $(basename "$BUNDLE")"
    rm -rf "$SDK" && mkdir -p "$SDK"
    tar -xJf "$BUNDLE" -C "$SDK" || die "cannot unpack $BUNDLE"
    touch "$stamp"
}

# newlib 3.3 headers patched to the newlib 4.x API that IDF 5.5 expects, plus libstdc++ 12.2
# headers configured for newlib (headers only: the .deb is unpacked, not installed).
make_sysroot() {
    [ -f "$SYSROOT/.ready" ] && return 0
    rm -rf "$SYSROOT" && mkdir -p "$SYSROOT/dl"
    cp -r /usr/include/newlib "$SYSROOT/newlib"
    sed -i 's/extern struct _reent \*const _global_impure_ptr/extern struct _reent *_global_impure_ptr/' \
        "$SYSROOT/newlib/sys/reent.h"
    sed -i 's/^#ifdef __rtems__$/#if defined(__rtems__) || defined(__XTENSA__)/' "$SYSROOT/newlib/sys/features.h"
    sed -i 's/\bfds_bits\b/__fds_bits/g' "$SYSROOT/newlib/sys/select.h"
    (cd "$SYSROOT/dl" && apt-get download libstdc++-arm-none-eabi-dev >/dev/null 2>&1) \
        || { apt-get update -qq && (cd "$SYSROOT/dl" && apt-get download libstdc++-arm-none-eabi-dev >/dev/null); } \
        || die "apt-get download libstdc++-arm-none-eabi-dev failed"
    dpkg -x "$SYSROOT"/dl/*.deb "$SYSROOT/dl/x"
    mv "$SYSROOT/dl/x/usr/include/newlib/c++" "$SYSROOT/c++"
    rm -rf "$SYSROOT/dl"
    touch "$SYSROOT/.ready"
}

# Wrappers named as IDF's toolchain file expects. They add the include dirs above; a link
# (only CMake's compiler probe links) becomes a relocatable link without any library.
make_wrappers() {
    mkdir -p "$TOOLBIN"
    local gccinc fixed cxx="$SYSROOT/c++/12.2.1"
    gccinc="$(xtensa-lx106-elf-gcc -print-file-name=include)"
    fixed="$(xtensa-lx106-elf-gcc -print-file-name=include-fixed)"
    local cinc="-isystem $gccinc -isystem $SYSROOT/newlib -isystem $fixed"
    local cxxinc="-isystem $cxx -isystem $cxx/arm-none-eabi -isystem $cxx/backward $cinc"
    for tool in gcc g++; do
        local inc="$cinc"; [ "$tool" = g++ ] && inc="$cxxinc"
        cat > "$TOOLBIN/xtensa-esp32-elf-$tool" <<EOF
#!/bin/sh
for a in "\$@"; do case "\$a" in -c|-E|-S|-M|-MM) exec xtensa-lx106-elf-$tool -nostdinc $inc "\$@";; esac; done
exec xtensa-lx106-elf-$tool -nostdinc $inc "\$@" -nostdlib -Wl,-r
EOF
        chmod +x "$TOOLBIN/xtensa-esp32-elf-$tool"
    done
    for tool in ar ranlib nm objcopy objdump size strip readelf ld as gcc-ar gcc-nm gcc-ranlib; do
        printf '#!/bin/sh\nexec xtensa-lx106-elf-%s "$@"\n' "$tool" > "$TOOLBIN/xtensa-esp32-elf-$tool"
        chmod +x "$TOOLBIN/xtensa-esp32-elf-$tool"
    done
}

make_venv() {
    [ -f "$VENV/.ready" ] && return 0
    say "creating the Python venv for IDF's CMake"
    rm -rf "$VENV"
    python3 -m venv "$VENV" || die "python3 -m venv failed"
    "$VENV/bin/pip" install -q esp-idf-kconfig 'idf-component-manager~=2.2' pyparsing click packaging \
        || die "pip install of IDF's Python packages failed"
    touch "$VENV/.ready"
}

configure() {
    rm -rf "$OUT" && mkdir -p "$OUT"
    say "configuring $FW for esp32 with IDF's CMake"
    if ! cmake -G Ninja -S "$FW" -B "$OUT/build" -DIDF_TARGET=esp32 -DCOMPONENTS=main \
        -DSDKCONFIG="$OUT/sdkconfig" -DEXTRA_COMPONENT_DIRS="$SDK/managed_components" -DPYTHON_DEPS_CHECKED=1 -DPYTHON="$VENV/bin/python" \
        > "$OUT/configure.log" 2>&1; then
        tail -n 40 "$OUT/configure.log"
        say "FAILED: IDF's CMake could not configure $FW (log: $OUT/configure.log)"
        exit 1
    fi
}

# The objects of the project's own components (main, robot_*) and of asio, which they use.
project_objects() {
    ninja -C "$OUT/build" -t targets all | cut -d: -f1 | grep -E '\.obj$' |
        grep -E '^esp-idf/(main|robot_[a-z_]+|espressif__[a-z_]+)/' | sort -u
}

compile() {
    local objs
    mapfile -t objs < <(project_objects)
    [ ${#objs[@]} -gt 0 ] || { say "FAILED: no objects of the project found"; exit 1; }
    say "compiling ${#objs[@]} objects with IDF's flags"
    if ! ninja -C "$OUT/build" -k 0 "${objs[@]}" > "$OUT/compile.log" 2>&1; then
        grep -E 'error:|warning:' "$OUT/compile.log" | sed "s|$ROOT/||" | sort -u | head -n 40
        say "FAILED: compile errors (log: $OUT/compile.log)"
        exit 1
    fi
    if grep -q 'warning:' "$OUT/compile.log"; then
        grep 'warning:' "$OUT/compile.log" | head -n 20
        say "FAILED: warnings"
        exit 1
    fi
    printf '%s\n' "${objs[@]}" | sed 's|^esp-idf/||' | sed 's|/CMakeFiles/[^/]*\.dir/| |' |
        awk '{n[$1]++} END {for (c in n) printf "  %-24s %d objects\n", c, n[c]}' | sort
    say "OK: ${#objs[@]} objects compiled against ESP-IDF v5.5.5, no error, no warning"
}

install_packages
unpack_sdk
make_sysroot
make_wrappers
make_venv
export IDF_PATH="$SDK/esp-idf" IDF_COMPONENT_MANAGER=0
export PATH="$TOOLBIN:$PATH" IDF_PYTHON_ENV_PATH="$VENV"
configure
compile
