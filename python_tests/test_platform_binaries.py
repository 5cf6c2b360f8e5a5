"""The other platform binaries of the packaged FMU, checked from Linux without running them:
the linux64 library's glibc baseline (its versioned symbol references) and the darwin64
universal binary's architectures and exported symbols (a small Mach-O reader; no macOS tools
needed). The Windows DLL is run for real under Wine in test_windows_dll.py.

Each test is skipped, with the reason `make fmu` recorded in target/fmu/platforms.txt, when the
binary was not built for that baseline/platform (`make cross-tools` installs zig,
cargo-zigbuild and the Rust targets).
"""

import pathlib
import re
import shutil
import struct
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMI_FUNCTIONS = 34
GLIBC_BASELINE = (2, 17)


def note(folder):
    p = ROOT / "target" / "fmu" / "platforms.txt"
    lines = p.read_text().splitlines() if p.exists() else []
    return next((l for l in lines if l.startswith(folder)), f"{folder}: no record in {p}")


def test_linux_library_needs_at_most_glibc_2_17(unzipped):
    if "built for" not in note("linux64"):
        pytest.skip(note("linux64"))
    so = pathlib.Path(unzipped) / "binaries" / "linux64" / "LocoTrackWear.so"
    objdump = shutil.which("objdump")
    if not objdump:
        pytest.skip("objdump (binutils) not found")
    out = subprocess.run([objdump, "-T", str(so)], check=True, capture_output=True, text=True).stdout
    versions = sorted({tuple(int(x) for x in m.groups()) for m in re.finditer(r"GLIBC_(\d+)\.(\d+)", out)})
    print("glibc symbol versions referenced:", ", ".join(f"{a}.{b}" for a, b in versions))
    assert versions, "no versioned glibc symbol found (not a glibc build?)"
    assert max(versions) <= GLIBC_BASELINE, f"needs glibc {max(versions)}"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True, text=True)
    fmi = [l.split()[-1] for l in nm.stdout.splitlines() if l.split()[-1].startswith("fmi2")]
    assert len(fmi) == FMI_FUNCTIONS


# --- Mach-O ---------------------------------------------------------------------------------
CPU = {0x01000007: "x86_64", 0x0100000C: "arm64"}


def macho_slices(data):
    """(cpu name, bytes) of every architecture of a (fat or thin) Mach-O file."""
    magic = struct.unpack(">I", data[:4])[0]
    if magic == 0xCAFEBABE:
        n = struct.unpack(">I", data[4:8])[0]
        out = []
        for i in range(n):
            cpu, _sub, off, size, _align = struct.unpack(">5I", data[8 + 20 * i: 28 + 20 * i])
            out.append((CPU.get(cpu, hex(cpu)), data[off:off + size]))
        return out
    if struct.unpack("<I", data[:4])[0] == 0xFEEDFACF:
        cpu = struct.unpack("<I", data[4:8])[0]
        return [(CPU.get(cpu, hex(cpu)), data)]
    raise AssertionError(f"not a Mach-O file (magic {magic:#x})")


def uleb(b, i):
    v, shift = 0, 0
    while True:
        c = b[i]
        i += 1
        v |= (c & 0x7F) << shift
        shift += 7
        if c < 0x80:
            return v, i


def trie_names(trie):
    """Symbol names of a Mach-O export trie."""
    names, stack = [], [(0, "")]
    while stack:
        off, prefix = stack.pop()
        size, i = uleb(trie, off)
        if size:
            names.append(prefix)
        i += size
        n = trie[i]
        i += 1
        for _ in range(n):
            j = trie.index(0, i)
            edge = trie[i:j].decode()
            child, i = uleb(trie, j + 1)
            stack.append((child, prefix + edge))
    return names


def macho_exports(m):
    """Exported symbol names of a thin 64-bit Mach-O image (export trie or symbol table)."""
    ncmds = struct.unpack("<I", m[16:20])[0]
    off = 32
    names = set()
    for _ in range(ncmds):
        cmd, size = struct.unpack("<2I", m[off:off + 8])
        if cmd in (0x22, 0x80000022):  # LC_DYLD_INFO(_ONLY): export_off, export_size last pair
            exp_off, exp_size = struct.unpack("<2I", m[off + 40:off + 48])
            if exp_size:
                names |= set(trie_names(m[exp_off:exp_off + exp_size]))
        elif cmd == 0x80000033:  # LC_DYLD_EXPORTS_TRIE
            d_off, d_size = struct.unpack("<2I", m[off + 8:off + 16])
            names |= set(trie_names(m[d_off:d_off + d_size]))
        elif cmd == 0x2:  # LC_SYMTAB
            symoff, nsyms, stroff, _ = struct.unpack("<4I", m[off + 8:off + 24])
            for k in range(nsyms):
                strx, ntype = struct.unpack("<IB", m[symoff + 16 * k: symoff + 16 * k + 5])
                if ntype & 0x01 and (ntype & 0x0E) == 0x0E:
                    end = m.index(0, stroff + strx)
                    names.add(m[stroff + strx:end].decode())
        off += size
    return names


def test_darwin_universal_binary_exports_the_fmi_functions(unzipped):
    dylib = pathlib.Path(unzipped) / "binaries" / "darwin64" / "LocoTrackWear.dylib"
    if not dylib.exists():
        pytest.skip(note("darwin64"))
    slices = macho_slices(dylib.read_bytes())
    assert sorted(c for c, _ in slices) == ["arm64", "x86_64"], [c for c, _ in slices]
    so = pathlib.Path(unzipped) / "binaries" / "linux64" / "LocoTrackWear.so"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True, text=True)
    linux = sorted("_" + l.split()[-1] for l in nm.stdout.splitlines() if l.split()[-1].startswith("fmi2"))
    assert len(linux) == FMI_FUNCTIONS
    for cpu, m in slices:
        exports = macho_exports(m)
        fmi = sorted(n for n in exports if n.startswith("_fmi2"))
        # zig's Mach-O linker does not apply rustc's export list: Rust's internal (mangled)
        # symbols are exported too (harmless under the two-level namespace; see the README)
        print(cpu, len(fmi), "FMI exports,", len(exports) - len(fmi), "other")
        assert fmi == linux, (cpu, fmi)
