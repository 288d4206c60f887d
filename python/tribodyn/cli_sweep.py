"""`tribodyn sweep CASE --set key=v1,v2,... -o OUT`: a sweep from the command line.

Exit codes: 0 every point done; 2 bad input (nothing ran); 3 some point failed (the others are in OUT
and in the store); 130 Ctrl-C, 143 SIGTERM (finished points stay in the store; run again to resume).
"""
from __future__ import annotations

import sys

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    import tomli as tomllib


def split_values(text: str) -> list[str]:
    """'1,2,[3,4],"a,b"' -> ['1', '2', '[3,4]', '"a,b"']: commas inside brackets or quotes do not split."""
    out, depth, quote, start = [], 0, "", 0
    for i, ch in enumerate(text):
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append(text[start:i])
            start = i + 1
    out.append(text[start:])
    return [s.strip() for s in out]


def parse_value(text: str):
    """A value as TOML reads it (373.15, 3, true, "x", [1, 2]); anything else is text (electric)."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def parse_set(option: str) -> tuple[str, list]:
    from tribodyn import InputError

    key, sep, values = option.partition("=")
    if not sep or not key.strip() or not values.strip():
        raise InputError(f"--set {option!r}: expected KEY=V1,V2,... (e.g. lubricant.temperature=353.15,373.15)")
    return key.strip(), [parse_value(v) for v in split_values(values)]


def add_executor_options(p) -> None:
    p.add_argument("--executor", choices=["process", "serial", "dask"], default="process",
                   help="where tasks run: a local process pool (default), this process, or Dask")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="Dask scheduler address (tcp://host:8786); without it --executor dask starts a local cluster")
    p.add_argument("-j", "--workers", type=int, default=None,
                   help="processes of the pool or of the local cluster (an [ehl] case: its C++ threads); default: all cores")


def executor_from_args(args):
    """(executor, close) for the options of add_executor_options."""
    import tribodyn

    if args.executor == "serial":
        return tribodyn.SerialExecutor(), lambda: None
    if args.executor == "process":
        return tribodyn.ProcessExecutor(args.workers), lambda: None
    try:
        from distributed import Client
    except ImportError:
        raise tribodyn.InputError("--executor dask: the distributed package is not installed "
                                  "(pip install 'tribodyn[dask]')") from None
    if args.scheduler:
        try:
            client = Client(args.scheduler, timeout=30)
        except (OSError, TimeoutError) as e:
            raise tribodyn.InputError(f"--scheduler {args.scheduler}: cannot connect ({e})") from None
    else:
        client = Client(n_workers=args.workers or None, threads_per_worker=1, processes=True)
    return tribodyn.DaskExecutor(client), client.close


def _sweep(args) -> int:
    import tribodyn
    from tribodyn.interrupts import Terminated, signals_raise

    with signals_raise():
        try:
            return _sweep_command(args)
        except KeyboardInterrupt:
            return 130
        except Terminated:
            return 143


def _sweep_command(args) -> int:
    import tribodyn

    if not args.set:
        raise tribodyn.InputError("tribodyn sweep: give at least one --set KEY=V1,V2,...")
    values = dict(parse_set(s) for s in args.set)
    from tribodyn.cli import input_files
    from tribodyn.output_path import check_output_path

    inputs = input_files(tribodyn.load_case(args.case))
    check_output_path(args.output, inputs)   # before the sweep, not after it
    store = args.store or f"{args.output}.points"
    executor, close = executor_from_args(args)
    try:
        ds = tribodyn.sweep(args.case, values, mode="zip" if args.zip else "product", executor=executor,
                            store=store, progress=not args.quiet)
    finally:
        close()
    from tribodyn.interrupts import deferred

    try:
        with deferred():
            out = tribodyn.save(ds, args.output, inputs)
    except OSError as e:
        raise tribodyn.InputError(f"-o {args.output}: cannot write the results ({e.strerror or e})") from None
    failed = int(ds.attrs["sweep_failed"])
    if not args.quiet:
        print(f"wrote {out}: {ds.attrs['sweep_points']} points, {failed} failed (store {store})")
    for message in sorted({m for m in ds["sweep_message"].values.ravel() if m}):
        print(f"tribodyn: point failed: {message}", file=sys.stderr)
    return 3 if failed else 0


def add_sweep_command(sub) -> None:
    """Adds `sweep` to the `tribodyn` command's subparsers."""
    p = sub.add_parser("sweep", help="run a case at several values of any case keys (one results file)")
    p.add_argument("case")
    p.add_argument("--set", action="append", metavar="KEY=V1,V2,...",
                   help="a key as in the case file and its values (repeat for more keys)")
    p.add_argument("--zip", action="store_true", help="pair the keys' values position by position "
                                                      "(default: every combination)")
    p.add_argument("-o", "--output", required=True, help="results file (.nc)")
    p.add_argument("--store", metavar="DIR", help="folder keeping finished points (default OUTPUT.points)")
    add_executor_options(p)
    p.add_argument("-q", "--quiet", action="store_true")
    p.set_defaults(fn=_sweep)
