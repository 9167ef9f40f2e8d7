"""The same short match of the bundled example through the `match` program and through
libmatch.match(), alternated, each in a fresh process; prints the wall times, their medians and
the final energies (which must agree).

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_vs_program.py [RUNS] [ITERATIONS]
"""
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "data" / "example"


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    iterations = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    work = pathlib.Path(tempfile.mkdtemp(prefix="python_vs_program_"))
    config = {  # configs/example.yaml without ground truth, cut to a few iterations
        "source": str(EXAMPLE / "spot.obj"), "target": str(EXAMPLE / "spot_deformed.obj"),
        "initial_map": {"method": "nearest"}, "energy": {"alpha": 20, "eta": 0.002},
        "schedule": {"beta": {"kind": "linear", "start": 1e3, "end": 2e5, "iterations": 60},
                     "gamma": {"kind": "constant", "value": 2e4}},
        "iterations": {"max": iterations},
        "solver": {"path": "lm", "linear_solver": "cg", "lm_max_iterations": 3}, "threads": 2,
        "output": {"directory": str(work / "out"), "panel": False, "progress": False, "checkpoint_interval": 0},
    }
    path = work / "run.yaml"
    path.write_text(json.dumps(config))
    in_python = (
        "import json, libmatch\n"
        f"VS, FS = libmatch.read_mesh({str(EXAMPLE / 'spot.obj')!r})\n"
        f"VT, FT = libmatch.read_mesh({str(EXAMPLE / 'spot_deformed.obj')!r})\n"
        f"r = libmatch.match(VS, FS, VT, FT, config={str(path)!r})\n"
        "print(repr(r.summary['final_energy']['total']))\n")
    times = {"program": [], "python": []}
    energies = {"program": set(), "python": set()}
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([str(ROOT / "build" / "bin" / "match"), "--config", str(path)], check=True,
                       capture_output=True)
        times["program"].append(time.perf_counter() - start)
        energies["program"].add(json.loads((work / "out" / "summary.json").read_text())["final_energy"]["total"])
        start = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", in_python], check=True, capture_output=True, text=True,
                             env=dict(os.environ)).stdout
        times["python"].append(time.perf_counter() - start)
        energies["python"].add(float(out.strip()))
    for name, values in times.items():
        print(f"{name:8s} runs {' '.join(f'{t:.2f}' for t in values)} s, median {statistics.median(values):.2f} s, "
              f"final energy {sorted(energies[name])}")
    print(f"ratio python/program of the medians: {statistics.median(times['python']) / statistics.median(times['program']):.3f}")


if __name__ == "__main__":
    main()
