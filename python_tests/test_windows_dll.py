"""The packaged Windows DLL (binaries/win64/LocoTrackWear.dll), run for real under Wine.

`fmu_build/fmucheck` (a dependency-free loader) is built for Linux and for Windows; each loads
its platform's library from the packaged FMU with the operating system's loader, runs the same
short case through the FMI 2.0 C ABI (20 steps of 1 ms) and prints every Real output. The two
must agree: the binaries are built from the same source with the same profile, but link
different C math libraries (glibc's and msvcrt's sin/cos/exp/pow differ in the last bit for some
arguments), so the outputs agree bit for bit where no such call is involved and otherwise
within a small relative tolerance.

Skipped, with the reason, when the FMU has no win64 binary (`make cross-tools` installs what the
cross build needs; `target/fmu/platforms.txt` says why it was not built) or Wine is missing.
Wine 8 (Debian 12) lacks bcryptprimitives.dll, which Rust's standard library imports on
Windows 10+; a shim (fmu_build/fmucheck/wine/bcryptprimitives.c, forwarding ProcessPrng to
RtlGenRandom) is built next to the test program for it. Real Windows has the DLL.
"""

import os
import pathlib
import shutil
import subprocess
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
TARGET = ROOT / "target"
CHECK = ROOT / "fmu_build" / "fmucheck"
WIN = "x86_64-pc-windows-gnu"
STEPS = 20

FMI_FUNCTIONS = 34


def platforms_note():
    p = TARGET / "fmu" / "platforms.txt"
    return p.read_text() if p.exists() else "(no target/fmu/platforms.txt)"


def wine64():
    for c in (shutil.which("wine64"), "/usr/lib/wine/wine64", shutil.which("wine")):
        if c and os.path.exists(c):
            return c
    return None


@pytest.fixture(scope="module")
def dll(unzipped):
    p = pathlib.Path(unzipped) / "binaries" / "win64" / "LocoTrackWear.dll"
    if not p.exists():
        pytest.skip("the FMU has no binaries/win64/LocoTrackWear.dll: " + platforms_note())
    return p


def objdump_exports(path):
    tool = shutil.which("x86_64-w64-mingw32-objdump")
    if not tool:
        pytest.skip("x86_64-w64-mingw32-objdump not found (binutils-mingw-w64-x86-64)")
    out = subprocess.run([tool, "-p", str(path)], check=True, capture_output=True, text=True).stdout
    names, inside = [], False
    for line in out.splitlines():
        if "[Ordinal/Name Pointer] Table" in line:
            inside = True
            continue
        if inside:
            line = line.strip()
            if not line.startswith("["):
                break
            names.append(line.split("]", 1)[1].strip())
    imports = [l.split(":", 1)[1].strip() for l in out.splitlines() if "DLL Name:" in l]
    return names, imports


def test_dll_exports_exactly_the_fmi_functions(dll, unzipped):
    names, imports = objdump_exports(dll)
    assert len(names) == FMI_FUNCTIONS, names
    assert all(n.startswith("fmi2") for n in names), names
    # the same functions as the Linux library
    so = pathlib.Path(unzipped) / "binaries" / "linux64" / "LocoTrackWear.so"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True, text=True)
    linux = sorted(l.split()[-1] for l in nm.stdout.splitlines() if l.split()[-1].startswith("fmi2"))
    assert sorted(names) == linux
    # only Windows system DLLs (no MinGW runtime to ship)
    system = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll",
              "bcryptprimitives.dll", "advapi32.dll"}
    for i in imports:
        assert i.lower() in system or i.lower().startswith("api-ms-win-"), i


def build_fmucheck(target=None):
    cmd = ["cargo", "build", "--release", "--quiet", "--manifest-path", str(CHECK / "Cargo.toml"),
           "--target-dir", str(TARGET / "fmucheck")]
    if target:
        cmd += ["--target", target]
    subprocess.run(cmd, check=True)
    sub = TARGET / "fmucheck" / (target or "") / "release"
    return sub / ("fmucheck.exe" if target else "fmucheck")


def real_outputs(md_path):
    root = ET.parse(md_path).getroot()
    out = []
    for sv in root.iter("ScalarVariable"):
        r = sv.find("Real")
        if sv.get("causality") == "output" and r is not None:
            out.append((int(sv.get("valueReference")), sv.get("name"), r.get("unit")))
    return root.get("guid"), out


def parse(text):
    return {int(l.split()[0]): (l.split()[1], float(l.split()[2])) for l in text.splitlines() if l.strip()}


# absolute floor of the comparison per unit (far below what any output resolves)
FLOOR = {"N": 1e-2, "N.m": 1e-2, "m": 1e-9, "m2": 1e-13, "rad": 1e-9, "1": 1e-9, "1/m": 1e-9,
         "m/s2": 1e-6, "rad/s": 1e-9, "m/s": 1e-9}


def test_windows_dll_under_wine_matches_the_linux_library(dll, unzipped, tmp_path):
    wine = wine64()
    if not wine:
        pytest.skip("Wine not found (`make cross-tools` installs wine64)")
    gcc = shutil.which("x86_64-w64-mingw32-gcc")
    if not gcc:
        pytest.skip("x86_64-w64-mingw32-gcc not found (`make cross-tools`)")
    native = build_fmucheck()
    exe = build_fmucheck(WIN)
    subprocess.run([gcc, "-shared", "-O2", "-o", str(exe.parent / "bcryptprimitives.dll"),
                    str(CHECK / "wine" / "bcryptprimitives.c"), "-ladvapi32"], check=True)
    guid, outs = real_outputs(pathlib.Path(unzipped) / "modelDescription.xml")
    vr_file = tmp_path / "vrs.txt"
    vr_file.write_text("".join(f"{vr}\n" for vr, _, _ in outs))
    res = pathlib.Path(unzipped) / "resources"
    so = pathlib.Path(unzipped) / "binaries" / "linux64" / "LocoTrackWear.so"
    lin = subprocess.run([str(native), str(so), guid, res.as_uri(), str(STEPS), str(vr_file)],
                         check=True, capture_output=True, text=True).stdout

    def winpath(p):
        return "Z:" + str(p).replace("/", "\\")

    env = dict(os.environ, WINEDEBUG="-all", WINEPREFIX=str(TARGET / "wineprefix"))
    run = subprocess.run([wine, str(exe), winpath(dll), guid, "file:///Z:" + res.as_posix(),
                          str(STEPS), winpath(vr_file)], capture_output=True, text=True, env=env,
                         timeout=900)
    assert run.returncode == 0, run.stderr[-2000:]
    a, b = parse(lin), parse(run.stdout)
    assert len(a) == len(outs) == len(b)
    identical, worst = 0, (0.0, "")
    for vr, name, unit in outs:
        (ba, x), (bb, y) = a[vr], b[vr]
        if ba == bb:
            identical += 1
            continue
        tol = 2e-3 * max(abs(x), abs(y)) + FLOOR.get(unit, 1e-9)
        assert abs(x - y) <= tol, f"{name} [{unit}]: linux {x!r} windows {y!r}"
        rel = abs(x - y) / max(abs(x), abs(y))
        worst = max(worst, (rel, name))
    print(f"{identical} of {len(outs)} Real outputs bit for bit identical after {STEPS} ms; "
          f"largest relative difference of the others {worst[0]:.2e} ({worst[1]})")
    assert identical > len(outs) // 2
