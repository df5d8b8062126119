#!/usr/bin/env python3
"""The dense grain pack of BM_Cycle_ContactGrains (benchmarks/grain_pack.cpp) as a deck file, so that
a whole run of it can be timed as any deck is, over MPI ranks too:

  python3 benchmarks/dense_pack_deck.py N OUT.yaml      (N x N grains of 10 x 10 zones)
  mpirun -np 2 build/openmp/crush run OUT.yaml --threads 1 --set time.max_cycles=40

N x N square sugar grains packed edge to edge (a 1e-9 relative gap), pressurised (1 kbar) and
confined by four rigid Kel-F walls: every neighbour pair pushes. The text is grain_pack.cpp's."""
import sys


def num(v):
    return repr(float(v))  # every digit (the 1e-9 gaps must survive)


def deck(n):
    side = 0.012
    pitch = side * (1.0 + 1e-9)
    span, wall = pitch * n, 0.1 * side
    ny = str(10 * n)
    d = ["title: bench_contact_grains", "mesh:", "  assembly:", "    pieces:", "      - name: grain",
         "        region: grains", "        rectangle: {length: 0.012, height: 0.012, nx: 10, ny: 10}",
         "        placements:"]
    for j in range(n):
        for i in range(n):
            d.append(f"          - {{x: {num(pitch * i)}, y: {num(pitch * j)}}}")
    c, reach = 0.5 * (n - 1) * pitch, 0.5 * span + wall + 1e-9 * side
    L, S, W = num(span + 2.0 * wall + 4e-9 * side), num(span), num(wall)
    d.append(f"      - {{name: left, region: wall, rectangle: {{length: {W}, height: {L}, nx: 1, ny: {ny}}}, "
             f"placements: [{{x: {num(c - reach + 0.5 * wall)}, y: {num(c)}}}]}}")
    d.append(f"      - {{name: right, region: wall, rectangle: {{length: {W}, height: {L}, nx: 1, ny: {ny}}}, "
             f"placements: [{{x: {num(c + reach - 0.5 * wall)}, y: {num(c)}}}]}}")
    d.append(f"      - {{name: floor, region: wall, rectangle: {{length: {S}, height: {W}, nx: {ny}, ny: 1}}, "
             f"placements: [{{x: {num(c)}, y: {num(c - reach + 0.5 * wall)}}}]}}")
    d.append(f"      - {{name: lid, region: wall, rectangle: {{length: {S}, height: {W}, nx: {ny}, ny: 1}}, "
             f"placements: [{{x: {num(c)}, y: {num(c + reach - 0.5 * wall)}}}]}}")
    d.append("boundaries:")
    for b in ("left.xmin", "left.xmax", "right.xmin", "right.xmax", "floor.ymin", "floor.ymax", "lid.ymin", "lid.ymax"):
        d.append(f"  - {{nodes: {b}, type: fixed}}")
    d += ["materials:", "  sugar:", "    eos: {mie_gruneisen: {rho0: 1.5805, c0: 0.304, s: 2.0, gamma0: 1.04}}",
          "    strength: {shear_modulus: 0.1, yield: {constant: {Y0: 1.1e-3}}}", "  kelf:",
          "    eos: {mie_gruneisen: {rho0: 2.02, c0: 0.1772, s: 1.763, gamma0: 0.4}}", "regions:",
          "  grains: {material: sugar, rho: 1.5805, p: 1.0e-3}", "  wall: {material: kelf, rho: 2.02, p: 0.0}",
          "contact: {}", "time: {end: 1.0}", "output: {snapshot_times: []}"]
    return "\n".join(d) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 3 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        sys.exit("usage: dense_pack_deck.py N OUT.yaml")
    with open(sys.argv[2], "x") as f:  # never overwrites a file
        f.write(deck(int(sys.argv[1])))
