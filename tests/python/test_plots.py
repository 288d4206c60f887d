"""tribodyn.plots.plot_planetary writes the paper's Figures 4-9 as PNGs, also for partial data."""

import warnings

import numpy as np
import pytest

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
MESHES = ("sun_planet_1", "ring_planet_1")   # the synthetic sweep's meshes: one planet of each type
ALL = ([f"fig4_dte_envelopes_{m}.png" for m in MESHES] + [f"fig5_dte_history_80kmh_{m}.png" for m in MESHES]
       + [f"fig6_dte_spectrum_engine_80kmh_{m}.png" for m in MESHES]
       + [f"fig7_film_history_80kmh_{m}.png" for m in MESHES] + ["fig8_min_film.png", "fig9_inefficiency.png"])


def _check_pngs(paths, outdir):
    for p in paths:
        data = p.read_bytes()
        assert data[:8] == PNG_MAGIC, p
        assert len(data) > 5000, p              # a drawn figure, not an empty canvas
    leftovers = [p.name for p in outdir.iterdir() if p.name.endswith(".tmp")]
    assert not leftovers                        # atomic writes leave no temporary files


def test_plot_planetary_writes_six_figures(synthetic_plots, synthetic_ds, tmp_path):
    out = tmp_path / "figs"
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # the full dataset needs no skipping
        paths = synthetic_plots.plot_planetary(synthetic_ds, out, dpi=60)
    assert [p.name for p in paths] == ALL
    assert all(p.parent == out for p in paths)
    _check_pngs(paths, out)
    assert sorted(p.name for p in out.iterdir()) == sorted(ALL)


def test_plot_planetary_one_mode_skips_engine_spectrum(synthetic_plots, synthetic_ds_one_mode,
                                                       tmp_path):
    with pytest.warns(UserWarning, match="fig6.*engine"):
        paths = synthetic_plots.plot_planetary(synthetic_ds_one_mode, tmp_path, dpi=60)
    assert [p.name for p in paths] == [n for n in ALL if not n.startswith("fig6")]
    _check_pngs(paths, tmp_path)
    # the spectrum of the mode that is there can still be asked for
    paths = synthetic_plots.plot_planetary(synthetic_ds_one_mode, tmp_path / "el", dpi=60,
                                           spectrum_mode="electric", figures=[6])
    assert [p.name for p in paths] == [f"fig6_dte_spectrum_electric_80kmh_{m}.png" for m in MESHES]
    with pytest.raises(ValueError, match="figure"):
        synthetic_plots.plot_planetary(synthetic_ds_one_mode, tmp_path, figures=[3])


def test_plot_planetary_single_speed_and_missing_data(synthetic_plots, synthetic_ds_one_speed,
                                                      tmp_path):
    paths = synthetic_plots.plot_planetary(synthetic_ds_one_speed, tmp_path / "a", dpi=60)
    assert [p.name for p in paths] == ALL
    _check_pngs(paths, tmp_path / "a")
    # no film data and NaN DTE in the engine record: draw the rest, say what was skipped
    ds = synthetic_ds_one_speed.drop_vars(["film_thickness", "film_min", "lambda_ratio",
                                           "lambda_min"])
    ds["dte"] = ds["dte"].where(ds["mode"] != "engine")
    with pytest.warns(UserWarning) as rec:
        paths = synthetic_plots.plot_planetary(ds, tmp_path / "b", dpi=60)
    names = [p.name for p in paths]
    assert names == ([f"fig4_dte_envelopes_{m}.png" for m in MESHES]
                     + [f"fig5_dte_history_80kmh_{m}.png" for m in MESHES] + ["fig9_inefficiency.png"])
    skipped = " ".join(str(w.message) for w in rec)
    for n in ("fig6", "fig7", "fig8"):
        assert n in skipped


def test_plot_planetary_names_follow_the_function_and_one_mesh_can_be_chosen(synthetic_plots, synthetic_ds,
                                                                            tmp_path):
    assert synthetic_plots.planetary_figure_names(MESHES) == ALL
    paths = synthetic_plots.plot_planetary(synthetic_ds, tmp_path, mesh="ring_planet_1", dpi=40, figures=[4, 8])
    assert [p.name for p in paths] == ["fig4_dte_envelopes_ring_planet_1.png", "fig8_min_film.png"]
    with pytest.raises(ValueError, match="mesh 'ring_planet_9'.*sun_planet_1"):
        synthetic_plots.plot_planetary(synthetic_ds, tmp_path, mesh="ring_planet_9")


def test_worst_meshes_pick_the_planet_with_the_largest_dte_range(synthetic_analysis, synthetic_ds):
    an = synthetic_analysis
    assert an.mesh_type("ring_planet_12") == "ring_planet" and an.mesh_type("pinion") == "pinion"
    # a second sun-planet mesh with twice the DTE swing of the first is the worst of its type
    extra = synthetic_ds.sel(mesh=["sun_planet_1"]).assign_coords(mesh=["sun_planet_2"])
    for v in ("dte", "dte_max", "dte_min"):
        extra[v] = 2.0 * extra[v]
    ds = synthetic_ds.reindex(mesh=["sun_planet_1", "ring_planet_1", "sun_planet_2"])
    for v in extra.data_vars:
        if "mesh" in extra[v].dims:
            ds[v].loc[{"mesh": "sun_planet_2"}] = extra[v].sel(mesh="sun_planet_2")
    assert an.worst_meshes(ds) == ["sun_planet_2", "ring_planet_1"]
    rows = an.summary_table(ds)
    assert [(r["mode"], r["mesh"]) for r in rows] == [("electric", "sun_planet_2"), ("engine", "sun_planet_2"),
                                                      ("electric", "ring_planet_1"), ("engine", "ring_planet_1")]


@pytest.mark.parametrize("fmt, magic", [("pdf", b"%PDF"), ("svg", b"<?xml")])
def test_figure_options_set_format_and_suffix(synthetic_plots, synthetic_ds, tmp_path, fmt, magic):
    with synthetic_plots.figure_options(format=fmt, dpi=50):
        paths = synthetic_plots.plot_planetary(synthetic_ds, tmp_path, figures=[9])
    assert [p.name for p in paths] == [f"fig9_inefficiency.{fmt}"]
    assert paths[0].read_bytes()[:len(magic)] == magic
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"fig9_inefficiency.{fmt}"]
    with pytest.raises(ValueError, match="figure format: expected one of png, pdf, svg, got 'jpg'"):
        with synthetic_plots.figure_options(format="jpg"):
            pass
    with pytest.raises(ValueError, match="figure dpi"):
        with synthetic_plots.figure_options(dpi=0):
            pass


def test_save_figure_replaces_atomically(synthetic_plots, tmp_path):
    from matplotlib.figure import Figure

    target = tmp_path / "x.png"
    target.write_bytes(b"old")
    fig = Figure()
    fig.add_subplot().plot(np.arange(3))
    synthetic_plots.save_figure(fig, target, dpi=40)
    assert target.read_bytes()[:8] == PNG_MAGIC
    assert [p.name for p in tmp_path.iterdir()] == ["x.png"]


def test_modules_stay_pure_python():
    """analysis and plots must import without the compiled tribodyn._core."""
    import ast
    from pathlib import Path

    root = Path(__file__).resolve().parents[2] / "python" / "tribodyn"
    for name in ("analysis.py", "plots.py"):
        tree = ast.parse((root / name).read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                mods = [node.module or ""] + [a.name for a in node.names]
            elif isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            else:
                continue
            assert not any("_core" in m for m in mods), (name, mods)


def test_plot_command_takes_mesh_format_and_dpi(synthetic_ds, tmp_path, capsys):
    # `tribodyn plot` on planetary results: --mesh picks one mesh, --format/--dpi set the files; a mesh that
    # is not there and --mesh on results without meshes are one-line input errors (exit 2).
    pytest.importorskip("tribodyn._core")
    from tribodyn.cli import main

    results = tmp_path / "sweep.nc"
    synthetic_ds.assign_attrs(study="planetary_hev").to_netcdf(results)
    out = tmp_path / "figs"
    assert main(["plot", str(results), "-o", str(out), "--mesh", "ring_planet_1", "--format", "svg",
                 "--dpi", "50"]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(n.replace(".png", ".svg") for n in ALL if "sun_planet" not in n)
    assert main(["plot", str(results), "-o", str(out), "--dpi", "0"]) == 2
    assert "--dpi / --format: figure dpi: expected an integer in [10, 2400], got 0" in capsys.readouterr().err
    assert main(["plot", str(results), "-o", str(out), "--mesh", "ring_planet_7"]) == 2
    assert "mesh 'ring_planet_7' is not in the results" in capsys.readouterr().err
    synthetic_ds.assign_attrs(study="ehl_contact").to_netcdf(tmp_path / "ehl.nc")
    assert main(["plot", str(tmp_path / "ehl.nc"), "-o", str(out), "--mesh", "x"]) == 2
    assert "figure option 'mesh': the figures of study 'ehl_contact' do not take it" in capsys.readouterr().err


def test_plot_command_compares_several_planetary_sweeps_on_one_figure(synthetic_ds, tmp_path, capsys, monkeypatch):
    # Two planetary sweeps (a case and its variant with 1.5x the DTE): one figure, every file on the same
    # axes; the curves drawn are each file's own DTE peak-to-peak (checked against the datasets).
    pytest.importorskip("tribodyn._core")
    from tribodyn.cli import main
    from tribodyn import analysis as an

    base = synthetic_ds.assign_attrs(study="planetary_hev", case_source="cases/planetary_hev.toml")
    variant = base.copy()
    for name in ("dte", "dte_max", "dte_min"):
        if name in variant:
            variant[name] = variant[name] * 1.5
    variant.attrs["case_edits"] = "{\"lubricant.temperature\": 373.15}"
    a, b = tmp_path / "a.nc", tmp_path / "b.nc"
    base.to_netcdf(a)
    variant.to_netcdf(b)
    out = tmp_path / "cmp"
    assert main(["plot", str(a), str(b), "-o", str(out)]) == 0
    assert [p.name for p in out.iterdir()] == ["compare_planetary.png"]
    assert "wrote" in capsys.readouterr().out

    import tribodyn.compare_figures as cf

    drawn = {}
    real_save = cf.save_figure

    def grab(fig, path, dpi=150):
        drawn["fig"] = fig
        return real_save(fig, path, dpi=dpi)

    monkeypatch.setattr(cf, "save_figure", grab)
    cf.plot_planetary_comparison({str(a): base, str(b): variant}, out)
    top = drawn["fig"].axes[0]
    labels = [line.get_label() for line in top.get_lines()]
    assert any("planetary_hev (lubricant.temperature = 373.15)" in s for s in labels), labels
    mesh = [m for m in an.worst_meshes(base) if an.mesh_type(m) == "sun_planet"][0]
    mode = str(base["mode"].values[0])
    expected = an.envelopes(base.sortby("vehicle_speed"), mesh)["dte_peak_to_peak"].sel(mode=mode).values * 1e6
    first = top.get_lines()[0].get_ydata()
    np.testing.assert_allclose(first, expected, rtol=1e-12)
    third = [l for l in top.get_lines() if "373.15" in l.get_label()][0].get_ydata()
    np.testing.assert_allclose(third, 1.5 * expected, rtol=1e-12)

    # A planetary file beside a file of another study: not compared, the hypoid path says why.
    base.assign_attrs(study="ehl_contact").to_netcdf(tmp_path / "ehl.nc")
    assert main(["plot", str(a), str(tmp_path / "ehl.nc"), "-o", str(out)]) == 2


def test_one_sweep_file_over_a_case_key_is_drawn_as_a_comparison(synthetic_ds, tmp_path):
    # `tribodyn sweep --set key=a,b` writes one file with the key as a dimension: each value is a curve.
    pytest.importorskip("tribodyn._core")
    import xarray as xr
    from tribodyn.cli import main
    from tribodyn.compare_figures import split_sweeps

    base = synthetic_ds.assign_attrs(study="planetary_hev", case_source="cases/planetary_hev.toml")
    hot = base.copy()
    hot["dte"] = hot["dte"] * 2.0
    swept = xr.concat([base, hot], dim=xr.DataArray([353.15, 373.15], dims="lubricant.temperature",
                                                    name="lubricant.temperature"))
    parts = split_sweeps({"t.nc": swept})
    assert list(parts) == ["t.nc: lubricant.temperature = 353.15", "t.nc: lubricant.temperature = 373.15"]
    xr.testing.assert_identical(parts["t.nc: lubricant.temperature = 373.15"]["dte"], hot["dte"].assign_coords(
        {"lubricant.temperature": 373.15}))
    path = tmp_path / "t.nc"
    swept.to_netcdf(path)
    assert main(["plot", str(path), "-o", str(tmp_path / "figs")]) == 0
    assert [p.name for p in (tmp_path / "figs").iterdir()] == ["compare_planetary.png"]
