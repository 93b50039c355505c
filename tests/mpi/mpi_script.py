"""What the distributed-run test scripts share: their common options and the environment
their mpirun jobs run in (one thread a rank, ranks that yield when idle, oversubscribed)."""
import argparse
import os


def parser():
    """--app, --mpirun, --case and --out, required; a script adds its own."""
    ap = argparse.ArgumentParser()
    for name in ("--app", "--mpirun", "--case", "--out"):
        ap.add_argument(name, required=True)
    return ap


def rank_env():
    return dict(os.environ, OMP_NUM_THREADS="1", OMPI_MCA_mpi_yield_when_idle="1",
                OMPI_MCA_rmaps_base_oversubscribe="1")


def finish(failures, ok):
    """The script's exit status: 1 after printing each failure, else 0 after `ok`."""
    if failures:
        print("\n".join("FAIL: " + f for f in failures))
        return 1
    print("OK: " + ok)
    return 0
