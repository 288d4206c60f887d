"""The `tribodyn` command: run, validate, plot, schema."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _run(args) -> int:
    import tribodyn

    case = tribodyn.load_case(args.case)
    inputs = input_files(case)
    from tribodyn.output_path import check_output_path

    check_output_path(args.output, inputs)   # before the run, not after it
    if args.executor == "process":   # the default pool; -j also sets an [ehl] case's C++ threads
        ds = tribodyn.run(case, progress=not args.quiet, workers=args.workers)
    else:
        from tribodyn.cli_sweep import executor_from_args

        executor, close = executor_from_args(args)
        try:
            ds = tribodyn.run(case, executor=executor, progress=not args.quiet)
        finally:
            close()
    out = tribodyn.save(ds, args.output, inputs)
    if not args.quiet:
        from tribodyn.summary import report

        print(report(ds))
        print(f"wrote {out}")
    if args.plots:
        for p in _plot_any(ds, args.plots, args):
            if not args.quiet:
                print(f"wrote {p}")
    return 0


def input_files(case) -> list[str]:
    """The files a case is read from (its file, a Python case's DATA, a hypoid case's mesh data): never
    overwritten by results."""
    files = [case.source_name, case.data_source]
    if case.study == "hypoid":
        files.append(case.compiled().mesh_data_path)
    return [f for f in files if f]


def _plot_any(ds, outdir, args):
    """The figures of whichever study produced ds (the study registry knows; Python cases included), in the
    format and resolution of the command line."""
    import tribodyn.studies

    with _figure_options(args):
        return tribodyn.studies.plot_results(ds, outdir, mesh=args.mesh)


def _figure_options(args):
    """The figure format and resolution of the command line (a context for save_figure), or InputError."""
    import tribodyn
    from tribodyn.plots import figure_options

    try:
        return figure_options(format=args.format, dpi=args.dpi)
    except ValueError as e:
        raise tribodyn.InputError(f"--dpi / --format: {e}") from None


def _add_figure_options(p):
    p.add_argument("--format", choices=["png", "pdf", "svg"], default="png", help="figure file format (default png)")
    p.add_argument("--dpi", type=int, default=None, help="figure resolution in dots per inch (default: each figure's own)")
    p.add_argument("--mesh", default=None,
                   help="planetary results: draw this mesh only (e.g. ring_planet_2); default: the worst planet of "
                        "every mesh type")


def _print_input_error(e) -> None:
    """An InputError on stderr, a line per problem (a case file's problems are reported together)."""
    for line in str(e).splitlines() or [""]:
        if line.strip() or not str(e).strip():
            print(f"tribodyn: input error: {line}", file=sys.stderr)


def _validate(args) -> int:
    import tribodyn

    failed = 0
    for path in args.cases:   # every file is checked; each problem of a file is one line on stderr
        try:
            c = tribodyn.validate(path)
        except tribodyn.InputError as e:
            _print_input_error(e)
            failed += 1
            continue
        print(f"{path}: valid ({c.describe()})")
    if failed and len(args.cases) > 1:
        print(f"tribodyn: {failed} of {len(args.cases)} case files failed", file=sys.stderr)
    return 2 if failed else 0


def _plot(args) -> int:
    import tribodyn

    from tribodyn.compare_figures import all_planetary, plot_planetary_comparison

    results, unreadable = {}, []
    if len(args.results) == 1 and not args.paper:
        ds = _load_results(args.results[0])
        if not all_planetary({args.results[0]: ds}):
            for p in _plot_any(ds, args.output, args):
                print(f"wrote {p}")
            return 0
        results[args.results[0]] = ds   # one `tribodyn sweep` file over case keys: compared below
    for r in args.results if not results else ():
        try:
            results[r] = tribodyn.load(r)
        except (OSError, ValueError) as e:   # missing, or not a results file: name it, draw the rest
            unreadable.append(f"{r}: cannot be read as a results file ({e})")
    if not args.paper and all_planetary(results) and not unreadable:
        # Several planetary sweeps (files, or the values of a `tribodyn sweep`): one figure, the same axes.
        if args.mesh is not None:
            raise tribodyn.InputError("--mesh: the comparison draws the worst planet of each mesh type of each file")
        with _figure_options(args):
            try:
                print(f"wrote {plot_planetary_comparison(results, args.output)}")
            except ValueError as e:
                raise tribodyn.InputError(str(e)) from None
        return 0
    # Several hypoid results (or --paper): the paper's numbered figures, each file identified by its attributes.
    from tribodyn.hypoid_figures import plot_paper_figures

    if args.mesh is not None:
        raise tribodyn.InputError("--mesh: the hypoid paper's figures have no meshes to choose")
    with _figure_options(args):
        paths, problems = plot_paper_figures(results, args.output)
    for p in paths:
        print(f"wrote {p}")
    for problem in unreadable + problems:
        print(f"tribodyn: input error: {problem}", file=sys.stderr)
    return 2 if problems else 0


def _load_results(path: str):
    """A results file, or InputError naming it (missing, not NetCDF, not readable)."""
    import tribodyn

    try:
        return tribodyn.load(path)
    except (OSError, ValueError) as e:
        reason = "no such file" if not Path(path).exists() else f"cannot be read as a results file ({e})"
        raise tribodyn.InputError(f"{path}: {reason}") from None


def _schema(args) -> int:
    from tribodyn import _core

    schemas = {"planetary_hev": _core.planetary_hev_schema_markdown, "hypoid": _core.hypoid_schema_markdown,
               "ehl_contact": _core.ehl_contact_schema_markdown, "gear_pair": _core.gear_pair_schema_markdown,
               "planetary": _core.planetary_schema_markdown,
               "double_helical_planetary": _core.double_helical_schema_markdown}
    print(schemas[args.study](), end="")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tribodyn", description="Gear tribo-dynamics studies from case files.")
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    parser.add_argument("--verbose", action="store_true",
                        help="with --version: also Python's, every dependency's and the C++ libraries' versions")
    sub = parser.add_subparsers(dest="command")
    p = sub.add_parser("run", help="run a case file and write a NetCDF results file")
    p.add_argument("case")
    p.add_argument("-o", "--output", required=True, help="results file (.nc)")
    from tribodyn.cli_sweep import add_executor_options
    add_executor_options(p)   # --executor process|serial|dask, --scheduler ADDR, -j N
    p.add_argument("--plots", metavar="DIR", help="also draw the study's figures into DIR")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress, no summary")
    _add_figure_options(p)
    p.set_defaults(fn=_run)
    p = sub.add_parser("validate", help="check case files without running them")
    p.add_argument("cases", nargs="+")
    p.set_defaults(fn=_validate)
    p = sub.add_parser("plot", help="draw the study's figures from a results file; from several planetary sweeps "
                                     "one figure comparing them (compare_planetary.png); from several hypoid "
                                     "results (complete, torsional, stiffer bearings; any order) the paper's Figs. 2-12")
    p.add_argument("results", nargs="+")
    p.add_argument("--paper", action="store_true",
                   help="hypoid: the paper's numbered figures even from one file (what is missing is reported)")
    p.add_argument("-o", "--output", default="figures", help="output folder")
    _add_figure_options(p)
    p.set_defaults(fn=_plot)
    p = sub.add_parser("schema", help="print the case-file reference (markdown)")
    p.add_argument("study", nargs="?", default="planetary_hev", choices=["planetary_hev", "hypoid", "ehl_contact", "gear_pair", "planetary",
                                                                "double_helical_planetary"])
    p.set_defaults(fn=_schema)
    from tribodyn.cli_sweep import add_sweep_command; add_sweep_command(sub)  # noqa: E702 (sweep: cli_sweep.py)
    args = parser.parse_args(argv)
    if args.version:
        from tribodyn.versions import version_text

        print(version_text(verbose=args.verbose))
        return 0
    if args.command is None:
        parser.error("a command is required: run, validate, plot or schema (tribodyn --help)")
    from tribodyn import InputError, SolverError

    try:
        return args.fn(args)
    except InputError as e:
        _print_input_error(e)
        return 2
    except SolverError as e:
        print(f"tribodyn: solver error: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("tribodyn: interrupted; no results file was written", file=sys.stderr)
        return 130
    except OSError as e:   # a results file that could not be written (a full disk): one line, nothing replaced
        print(f"tribodyn: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
