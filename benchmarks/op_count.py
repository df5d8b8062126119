#!/usr/bin/python3
"""Count the vector floating-point work the host SIMD kernels compile to, per pack of 8 zones.

usage: benchmarks/op_count.py [BINARY]     (default build/openmp/benchmarks/crush_bench)

Disassembles the binary (objdump) and, for each hot kernel body, counts its 512-bit (zmm)
instructions: multiplies, adds/subtracts, divides, square roots, and the rest (compares, blends,
moves, shuffles, loads/stores). The counts are static (every instruction of the body once): a
block whose viscosity corners or MK iterations are skipped runs fewer, a block whose MK solve
iterates runs the residual once per iteration. They bound what the full cycle must compute, and
with the machine's FP throughput they give a compute floor next to the bandwidth floor of
docs/performance.md ("Compute floor").

Throughput assumed (this machine's AMD Zen 5, CPU family 1Ah, measured by the micro-benchmarks in
docs/performance.md "Compute floor"): two zmm multiplies and two zmm adds per cycle (full-width
512-bit pipes), a zmm divide every 4.2 cycles and a zmm square root every 8 on the divider.
"""
import re
import subprocess
import sys

KERNELS = [  # (label, a unique piece of the demangled symbol)
    ("zone forces", "zone_forces(crush::Mesh const&, crush::ZoneState const&, crush::HydroParams const&, double)::{lambda(int)#1}::operator()"),
    ("tensor viscosity", "tensor_viscosity<double __vector(8)>"),
    ("zone update", "ZoneEnd::operator()"),
    ("MK solve (once)", "mk_eval<double __vector(8)>"),
    ("MK residual (per call)", "mk_residual<double __vector(8)>"),
]
MUL = re.compile(r"^v(mul|fmadd|fmsub|fnmadd|fnmsub)\w*pd$")
ADD = re.compile(r"^v(add|sub|max|min)pd$")


def bodies(binary):
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", binary], capture_output=True, text=True,
                         check=True).stdout
    for block in out.split("\n\n"):
        lines = block.split("\n")
        if lines and lines[0].endswith(">:"):
            yield lines[0], [l.split("\t")[-1].strip() for l in lines[1:] if "\t" in l]


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/openmp/benchmarks/crush_bench"
    found = {}
    for head, ins in bodies(binary):
        for label, key in KERNELS:
            if key in head and label not in found:
                c = {"mul": 0, "add": 0, "div": 0, "sqrt": 0, "other": 0}
                for i in ins:
                    if "zmm" not in i:
                        continue
                    op = i.split()[0]
                    if MUL.match(op):
                        c["mul"] += 1
                    elif ADD.match(op):
                        c["add"] += 1
                    elif op == "vdivpd":
                        c["div"] += 1
                    elif op == "vsqrtpd":
                        c["sqrt"] += 1
                    else:
                        c["other"] += 1
                found[label] = c
    print(f"{'kernel (static, per 8 zones)':28s} {'mul':>5s} {'add':>5s} {'div':>4s} {'sqrt':>4s} {'other':>6s}"
          f" {'FP cycles':>9s} {'divider cycles':>14s}")
    for label, _ in KERNELS:
        c = found.get(label)
        if c is None:
            print(f"{label:28s} (not found: an AVX-512 build is needed)")
            continue
        fp = (max(c["mul"], c["add"]) + 1) // 2
        dv = 4.2 * c["div"] + 8.0 * c["sqrt"]
        print(f"{label:28s} {c['mul']:5d} {c['add']:5d} {c['div']:4d} {c['sqrt']:4d} {c['other']:6d} {fp:9d}"
              f" {dv:14.0f}")
    return 0 if found else 1


if __name__ == "__main__":
    sys.exit(main())
