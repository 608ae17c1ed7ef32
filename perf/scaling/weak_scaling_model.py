#!/usr/bin/python3
"""Weak-scaling model of a decomposed ShockBench run (docs/mpi-scaling.md).

Inputs are measured: the run.json of a decomposed run (its halo and particle counts and bytes
sent per step give the halo depth and the traffic), and the single-rank cost per particle-step.
The network is assumed (--latency, --bandwidth). Prints, for each rank count, the predicted time
of one step of N particles per rank and the parallel efficiency against one rank with N.

  weak_scaling_model.py RUN_JSON --particle-step-s T [--per-rank 1e6] [--ranks 64,512,4096]
"""

import argparse
import json
import math
import sys


def halo_depth(owned, halo):
    """Mean spacings of halo around a cubic domain of `owned` particles holding `halo`."""
    side = owned ** (1.0 / 3.0)
    return side * ((1.0 + halo / owned) ** (1.0 / 3.0) - 1.0) / 2.0


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run_json", help="run.json of a decomposed 3D run (ranks >= 8 fits best)")
    p.add_argument("--particle-step-s", type=float, required=True,
                   help="seconds per particle-step on one rank with its threads")
    p.add_argument("--per-rank", type=float, default=1e6, help="particles per rank")
    p.add_argument("--ranks", default="64,512,4096", help="rank counts to predict")
    p.add_argument("--latency", type=float, default=2e-6, help="seconds per message")
    p.add_argument("--bandwidth", type=float, default=1e9,
                   help="bytes per second into one rank (its share of the node's link)")
    p.add_argument("--neighbours", type=int, default=26, help="ranks a domain exchanges with")
    p.add_argument("--list-share", type=float, default=0.10,
                   help="share of a step spent building neighbour lists (they include the halo)")
    p.add_argument("--imbalance", type=float, default=0.05,
                   help="largest domain over the mean, minus 1 (the rebalance threshold)")
    a = p.parse_args()

    with open(a.run_json) as f:
        run = json.load(f)
    d = run.get("decomposition")
    if not d or run.get("dim") != 3:
        sys.exit(f"{a.run_json}: not a decomposed 3D run")
    owned, halo = d["particles"], d["halo"]
    depth = sum(halo_depth(o, h) for o, h in zip(owned, halo)) / len(owned)
    # Values on the wire per halo particle and step: both refreshes, and a full copy at rebuilds.
    per_step_values = (2 * 3 + 4) + 8
    full_values = 3 * 3 + 15
    rebuilds = run["neighbour_rebuilds"] / max(run["steps"], 1)

    n = a.per_rank
    side = n ** (1.0 / 3.0)
    fraction = (1.0 + 2.0 * depth / side) ** 3 - 1.0
    bytes_per_step = fraction * n * 8 * (per_step_values + rebuilds * full_values)
    compute = a.particle_step_s * n
    print(f"measured: {len(owned)} ranks, halo depth {depth:.2f} spacings, "
          f"{rebuilds:.2f} rebuilds per step")
    print(f"model at {n:.0f} particles per rank: halo/owned {fraction:.3f}, "
          f"{bytes_per_step / 1e6:.1f} MB sent per rank per step, compute {compute:.3f} s")
    print(f"{'ranks':>6} {'halo s':>8} {'msgs s':>8} {'alltoallv s':>12} {'efficiency':>10} "
          f"{'with imbalance':>15} {'neighbour-only':>15}")
    exchanges = 2 + rebuilds
    for k in [int(x) for x in a.ranks.split(",")]:
        lists = compute * a.list_share * fraction  # the lists also hold the halo
        volume = bytes_per_step / a.bandwidth
        # Per exchange: the counts (Bruck, log2 K rounds), then MPI_Alltoallv: the library visits
        # every rank (K messages, most of them empty) unless the exchange is neighbour-only.
        counts = exchanges * math.log2(k) * a.latency
        alltoallv = exchanges * k * a.latency
        neighbour = exchanges * a.neighbours * a.latency
        reductions = 12 * math.log2(k) * a.latency
        base = compute + lists + volume + counts + reductions
        e = compute / (base + alltoallv)
        e_neighbour = compute / (base + neighbour)
        print(f"{k:>6} {volume:>8.4f} {counts + reductions:>8.5f} {alltoallv:>12.4f} {e:>10.3f} "
              f"{e / (1 + a.imbalance):>15.3f} {e_neighbour / (1 + a.imbalance):>15.3f}")


if __name__ == "__main__":
    main()
