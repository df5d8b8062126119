#!/usr/bin/python3
"""Merge Google Benchmark JSON files of the same benchmarks run several times (bench.sh's rounds,
1 and 2 threads interleaved so that both see the same phases of a noisy machine): keep, per
benchmark, the run with the highest rate. usage: best_of.py OUT.json IN1.json [IN2.json ...]"""
import json
import sys

RATES = ("zone_cycles_per_s", "zone_solves_per_s", "bytes_per_s")


def rate(b):
    return next((b[k] for k in RATES if k in b), 1.0 / max(b.get("real_time", 1.0), 1e-300))


def main(out, paths):
    docs = [json.load(open(p)) for p in paths]
    best = {}
    for d in docs:
        for b in d["benchmarks"]:
            if b["name"] not in best or rate(b) > rate(best[b["name"]]):
                best[b["name"]] = b
    merged = dict(docs[0])
    merged["benchmarks"] = [best[b["name"]] for b in docs[0]["benchmarks"]]
    merged["context"] = dict(docs[0]["context"], crush_rounds=sum(d["context"].get("crush_rounds", 1) for d in docs))
    json.dump(merged, open(out, "w"), indent=1)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
