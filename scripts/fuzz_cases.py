"""A bounded fuzzing run of the case readers (issue 14): mutated case and data files through the Python loader
and, behind it, the C++ schemas (one reader for both front ends). Every input must be accepted or raise
tribodyn.InputError with a message (the rule of tests/python/test_fuzz_replay.py, which replays a fixed
sample in CI); anything else (another exception, a crash, a hang) is a finding: the input is written to
--found and the run exits 1.

Two engines:
- atheris (coverage-guided over the Python loader, `pip install atheris`): bytes mutated by libFuzzer, seeded
  with the shipped cases and the committed corpus;
- without atheris, or with --random: the replay test's structured mutations, stacked 1-3 deep, from a seed.

    python3 scripts/fuzz_cases.py [--runs 10000] [--random] [--seed 1] [--found tests/data/fuzz/found]

Run from the checkout with the package importable (PYTHONPATH=python, or the .venv).
"""
from __future__ import annotations

import argparse
import importlib.util
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _replay_module():
    """The replay test's mutations and acceptance rule (one definition for CI and this run)."""
    spec = importlib.util.spec_from_file_location("fuzz_replay", ROOT / "tests" / "python" / "test_fuzz_replay.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _targets():
    """(name, seed text, check(text, source)) for every reader fuzzed: the TOML cases, the double-helical data and
    the hypoid mesh data."""
    from tribodyn.double_helical import parse_data

    replay = _replay_module()
    out = [(p, p.read_text(), replay._python_accepts_or_input_error) for p in replay.SEEDS]

    def data_accepts_or_input_error(text, source):
        import tribodyn

        try:
            parse_data(text, source)
        except tribodyn.InputError as e:  # the same message rule as the case files'
            message = str(e).strip()
            assert message, f"{source}: empty message"
            replay._problem_lines_are_well_formed(message.splitlines(), source, message)

    for p in (ROOT / "cases" / "data" / "double_helical_planetary.toml", ROOT / "tests" / "data" / "double_helical_short.toml"):
        out.append((p, p.read_text(), data_accepts_or_input_error))

    # The hypoid mesh data, read with the case that names it (validation reads it): mutated, written to a
    # scratch file, and the short hypoid case validated against it.
    import tempfile

    mesh = ROOT / "cases" / "data" / "hypoid_mesh_light_truck.toml"
    scratch = Path(tempfile.mkdtemp(prefix="tribodyn_fuzz_mesh_"))
    case_text = (ROOT / "tests" / "data" / "hypoid_short.toml").read_text().replace(
        "../../cases/data/hypoid_mesh_light_truck.toml", str(scratch / "mesh.toml"))

    def mesh_accepts_or_input_error(text, source):
        (scratch / "mesh.toml").write_text(text, encoding="utf-8", errors="replace")
        replay._python_accepts_or_input_error(case_text, str(scratch / "case.toml"))

    out.append((mesh, mesh.read_text(), mesh_accepts_or_input_error))
    return replay, out


class Finder:
    """Runs one input through its reader; a failure other than InputError is saved and counted."""

    def __init__(self, found: Path, stop_at_finding: bool = False):
        self.found, self.runs, self.findings, self.started = found, 0, 0, time.perf_counter()
        self.stop_at_finding = stop_at_finding  # atheris: re-raise, so libFuzzer reports and stops

    def check(self, text: str, seed: Path, check) -> None:
        self.runs += 1
        source = str(seed.parent / f"fuzz_{seed.stem}.toml")  # beside the seed: relative data paths resolve
        try:
            check(text, source)
        except Exception as e:  # noqa: BLE001 - anything but InputError is what we look for
            self.findings += 1
            self.found.mkdir(parents=True, exist_ok=True)
            path = self.found / f"{seed.stem}_{self.runs:06d}.toml"
            path.write_text(text, errors="replace")
            print(f"finding {self.findings}: {type(e).__name__}: {str(e)[:200]} -> {path}", flush=True)
            if self.stop_at_finding:
                raise
        if self.runs % 1000 == 0:
            print(f"{self.runs} inputs, {self.findings} findings, {time.perf_counter() - self.started:.0f} s", flush=True)


def run_random(finder: Finder, replay, targets, runs: int, seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(runs):
        path, text, check = targets[rng.randrange(len(targets))]
        for _ in range(rng.randint(1, 3)):
            text = replay._mutate(text, rng) or text
        finder.check(text, path, check)


def run_atheris(finder: Finder, targets, runs: int, seed: int) -> None:
    import atheris

    def one_input(data: bytes) -> None:
        if not data:
            return
        path, _, check = targets[data[0] % len(targets)]
        finder.check(data[1:].decode("utf-8", errors="replace"), path, check)

    import tempfile

    corpus = Path(tempfile.mkdtemp(prefix="tribodyn_fuzz_seeds_"))  # libFuzzer adds what it finds here
    for i, (path, text, _) in enumerate(targets):
        (corpus / f"{i:02d}_{path.stem}").write_bytes(bytes([i]) + text.encode())
    for p in sorted((ROOT / "tests" / "data" / "fuzz").glob("*.toml")):
        (corpus / f"corpus_{p.stem}").write_bytes(bytes([0]) + p.read_bytes())
    atheris.Setup([sys.argv[0], f"-runs={runs}", f"-seed={seed}", "-max_len=65536", "-timeout=60", str(corpus)],
                  one_input)
    atheris.Fuzz()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10000, help="inputs to try")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--random", action="store_true", help="structured random mutations even if atheris is installed")
    ap.add_argument("--found", type=Path, default=ROOT / "tests" / "data" / "fuzz" / "found",
                    help="folder for inputs that failed other than with InputError")
    args = ap.parse_args()
    use_atheris = not args.random and importlib.util.find_spec("atheris") is not None
    if use_atheris:  # coverage of tribodyn's own Python (loader, guards, readers' wrappers), imported instrumented
        import atheris

        with atheris.instrument_imports(include=["tribodyn"]):
            import tribodyn.case  # noqa: F401
            import tribodyn.case_guard  # noqa: F401
            import tribodyn.double_helical  # noqa: F401
            import tribodyn.studies  # noqa: F401
    replay, targets = _targets()
    finder = Finder(args.found, stop_at_finding=use_atheris)
    print(f"fuzzing {len(targets)} readers with {'atheris' if use_atheris else 'structured random mutations'}, "
          f"{args.runs} inputs, seed {args.seed}", flush=True)
    if use_atheris:
        run_atheris(finder, targets, args.runs, args.seed)  # libFuzzer exits the process itself at the end
    else:
        run_random(finder, replay, targets, args.runs, args.seed)
    print(f"done: {finder.runs} inputs, {finder.findings} findings, {time.perf_counter() - finder.started:.0f} s")
    return 1 if finder.findings else 0


if __name__ == "__main__":
    sys.exit(main())
