"""Figures of the double-helical study (one PNG per finding) and its run summary."""
from __future__ import annotations

import os

import numpy as np

TYPES = (("sun_planet", "sun–planet (external)"), ("ring_planet", "ring–planet (internal)"))
RPM = 60 / (2 * np.pi)


def _fig(rows=1, cols=2, size=(10, 4)):
    from matplotlib.figure import Figure  # no pyplot: the session's backend and figures stay untouched

    fig = Figure(figsize=size, layout="constrained")
    return fig, fig.subplots(rows, cols)


def _save(fig, outdir, name):
    from ..plots import save_figure

    return str(save_figure(fig, os.path.join(outdir, name), dpi=120))


def _amplitude_panels(ds, prefix, x, xlabel, outdir, name, title):
    fig, (a, b) = _fig()
    for t, label in TYPES:
        a.plot(x, ds[f"{prefix}_{t}_displacement_amplitude"] * 1e6, "o-", label=label)
        b.plot(x, ds[f"{prefix}_{t}_acceleration_amplitude"], "o-", label=label)
    a.set_ylabel("displacement amplitude along the LOA [µm]")
    b.set_ylabel("acceleration amplitude along the LOA [m/s²]")
    for ax in (a, b):
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    a.legend(loc="best", fontsize=8)
    fig.suptitle(title)
    return _save(fig, outdir, name)


def plot_all(ds, outdir) -> list[str]:
    os.makedirs(outdir, exist_ok=True)
    out = []
    if "speed" in ds.dims:
        out.append(_amplitude_panels(ds, "speed_sweep", ds.speed * RPM, "input speed [rpm]", outdir,
                                     "dh_speed_sweep.png",
                                     f"Constant input torque {ds.attrs.get('nominal_input_torque_N_m', float('nan')) / 1e3:.1f} kN m"))
    if "torque" in ds.dims:
        out.append(_amplitude_panels(ds, "torque_sweep", ds.torque / 1e3, "input torque [kN m]", outdir,
                                     "dh_torque_sweep.png", "Constant input speed"))
    if "wear_step" in ds.dims:
        out += [_wear_depth(ds, outdir), _wear_amplitudes(ds, outdir)]
    if "lubrication" in ds.dims:
        out.append(_lubrication(ds, outdir))
    if "mode" in ds.dims:
        out.append(_campbell(ds, outdir))
    if "map_x" in ds.dims:
        out.append(_maps(ds, outdir))
    if "sun_planet_analytical_central_film" in ds:
        out.append(_numerical_vs_analytical(ds, outdir))
    if "iteration" in ds.dims:
        out.append(_convergence(ds, outdir))
    return out


def _wear_depth(ds, outdir):
    fig, axes = _fig(1, 3, (13, 4))
    panels = (("sun", "sun_planet", "sun"), ("planet", None, "planet"), ("ring", "ring_planet", "ring"))
    for ax, (flank, path, title) in zip(axes, panels):
        series = ([("planet_sun_side", "sun_planet", "sun side"), ("planet_ring_side", "ring_planet", "ring side")]
                  if flank == "planet" else [(flank, path, "")])
        for f, p, tag in series:
            cycles = ds[f"wear_member_cycles_{f}"].values
            x = ds[f"{p}_position"].values * 1e3
            for target in (1e6, 2e6, 3e6):
                if cycles.max() < 0.95 * target:
                    continue
                i = int(np.argmin(np.abs(cycles - target)))
                ax.plot(x, ds[f"wear_depth_{f}"].values[i] * 1e6, "o-",
                        label=f"{tag} {cycles[i] / 1e6:.2f} M cycles".strip())
        ax.set_title(title)
        ax.set_xlabel("position on the path of contact [mm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper center")
    axes[0].set_ylabel("wear depth [µm]")
    fig.suptitle("Archard wear depth along the line of action (each member's own contact passes)")
    return _save(fig, outdir, "dh_wear_depth.png")


def _wear_amplitudes(ds, outdir):
    fig, (a, b) = _fig()
    c = ds.wear_cycles.values / 1e6
    for t, label in TYPES:
        a.plot(c, ds[f"wear_{t}_displacement_amplitude"] * 1e6, "o-", label=label)
        b.plot(c, ds[f"wear_{t}_acceleration_amplitude"], "o-", label=label)
    stages = ds.wear_stage.values
    for ax in (a, b):
        for s, colour in (("running_in", "tab:green"), ("stable", "tab:blue"), ("severe", "tab:red")):
            sel = c[stages == s]
            if sel.size:
                ax.axvspan(sel.min() - 0.05, sel.max() + 0.05, color=colour, alpha=0.08, label=s.replace("_", "-"))
        ax.set_xlabel("sun revolutions [million]")
        ax.grid(alpha=0.3)
    a.set_ylabel("displacement amplitude [µm]")
    b.set_ylabel("acceleration amplitude [m/s²]")
    a.legend(fontsize=7, loc="best")
    fig.suptitle("Vibration amplitudes through the wear stages")
    return _save(fig, outdir, "dh_wear_amplitudes.png")


def _lubrication(ds, outdir):
    fig, (a, b) = _fig()
    x = ds.lubrication_speed.values * RPM
    for state in ds.lubrication.values:
        sel = ds.sel(lubrication=state)
        mu = float(sel.lubrication_mean_friction_coefficient.mean())
        a.plot(x, sel.lubrication_sun_planet_displacement_amplitude * 1e6, "o-", label=f"{state} (mean µ {mu:.3f})")
        b.plot(x, sel.lubrication_sun_planet_acceleration_amplitude, "o-", label=state)
    a.set_ylabel("sun–planet displacement amplitude [µm]")
    b.set_ylabel("sun–planet acceleration amplitude [m/s²]")
    for ax in (a, b):
        ax.set_xlabel("input speed [rpm]")
        ax.grid(alpha=0.3)
    a.legend(fontsize=7, loc="best")
    fig.suptitle("Lubrication state: boundary, mixed, full-film EHL")
    return _save(fig, outdir, "dh_lubrication_states.png")


def _campbell(ds, outdir):
    fig, ax = _fig(1, 1, (7, 5))
    speed = ds.modes_speed.values * RPM
    fm = ds.sweep_mesh_frequency.values
    top = 4 * fm.max()
    for f in ds.natural_frequency.values:
        if 1.0 < f < top:
            ax.axhline(f, color="0.7", lw=0.7)
    for h in (1, 2, 3):
        ax.plot(speed, h * fm, lw=2, label=f"{h} × mesh frequency")
    ax.set_xlabel("input speed [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_ylim(0, top)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Natural frequencies (grey) and mesh orders of the speed sweep")
    return _save(fig, outdir, "dh_modes_campbell.png")


def _maps(ds, outdir):
    names = [v for v in ("map_pressure", "map_film", "map_temperature_mid") if v in ds]
    fig, axes = _fig(1, len(names), (5 * len(names), 4.6))
    axes = np.atleast_1d(axes)
    # The solver's coordinates are x / a, y / a (a the Hertz half-width along x): drawn in mm.
    a_mm = ds.attrs.get("map_hertz_half_width_x", float("nan")) * 1e3
    # A long ellipse (the aligned tooth contact: the domain ~8x taller than wide) at equal scales leaves slivers
    # of panels: x is then stretched, and the label says by how much.
    box = 1.25  # panel height / width when stretched
    stretch = float(np.ptp(ds.map_y.values) / max(np.ptp(ds.map_x.values), 1e-30))
    x_label = "x along the entrainment [mm]" + (f" (x scale {stretch / box:.0f}x the y scale)" if stretch > 3 else "")
    hc = ds.attrs.get("map_central_film", float(ds.map_film.min()) if "map_film" in ds else 1.0)
    hmin = ds.attrs.get("map_minimum_film", 0.5 * hc)
    scale = {"map_pressure": (1e-9, "pressure [GPa]", None),
             # the gap grows to mm at the domain's corners: the colours span the film inside the contact
             "map_film": (1e6, "film [µm] (clipped at 1.6 × central)", (0.9 * hmin * 1e6, 1.6 * hc * 1e6)),
             "map_temperature_mid": (1.0, "mid-film temperature [K]", None)}
    for ax, v in zip(axes, names):
        k, label, limits = scale[v]
        vmin, vmax = limits if limits else (None, None)
        im = ax.pcolormesh(ds.map_x * a_mm, ds.map_y * a_mm, ds[v] * k, shading="auto", vmin=vmin, vmax=vmax)
        fig.colorbar(im, ax=ax, label=label, extend="max" if limits else "neither")
        ax.set_xlabel(x_label)
        ax.set_ylabel("y [mm]")
        if stretch <= 3:
            ax.set_aspect("equal")
        else:
            ax.set_box_aspect(box)
    grid = ds.attrs.get("map_grid", "")
    change = ds.attrs.get("map_grid_change_central")
    note = f"; {grid} grid, central film {hc * 1e9:.0f} nm" + (
        f" (change from the next coarser grid {change:.0%})" if change is not None else "")
    fig.suptitle(f"Most loaded contact ({ds.attrs.get('map_mesh_type', '').replace('_', '–')}, "
                 f"{ds.attrs.get('map_load_N', 0):.0f} N{note})")
    return _save(fig, outdir, "dh_contact_maps.png")


def _numerical_vs_analytical(ds, outdir):
    """Film, friction and flash temperature along each path: the numerical EHL of the coupled point (solid)
    against the analytical model at the same loads and conditions (dashed)."""
    fig, axes = _fig(1, 3, (14, 4.2))
    panels = (("central_film", 1e6, "central film [µm]"), ("friction_coefficient", 1.0, "friction coefficient [-]"),
              ("flash_temperature", 1.0, "largest temperature rise [K]"))
    for ax, (var, k, label) in zip(axes, panels):
        for (t, name), colour in zip(TYPES, ("tab:blue", "tab:orange")):
            x = ds[f"{t}_position"].values * 1e3
            numerical = ds[f"{t}_numerical_{var}"] if f"{t}_numerical_{var}" in ds else ds[f"{t}_{var}"]
            ax.plot(x, numerical * k, "o-", color=colour, label=f"{name}, numerical EHL")
            analytical = ds[f"{t}_analytical_{var}"]
            if bool(np.isfinite(analytical).any()):
                ax.plot(x, analytical * k, "s--", color=colour, mfc="none", label=f"{name}, analytical")
            else:
                ax.set_title("numerical only (the analytical model has no temperature)", fontsize=9)
        ax.set_xlabel("position on the path of contact [mm]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=4, fontsize=8)
    fig.suptitle("Nominal point: numerical thermal Ree–Eyring mixed EHL against the analytical contact (same loads)")
    return _save(fig, outdir, "dh_numerical_vs_analytical.png")


def _convergence(ds, outdir):
    fig, ax = _fig(1, 1, (6, 4))
    r = ds.convergence_residual.values
    ax.semilogy(ds.iteration.values[1:], r[1:], "o-")
    tol = ds.attrs.get("coupling_tolerance")
    if tol:
        ax.axhline(tol, color="tab:red", ls="--", label=f"tolerance {tol:g}")
        ax.legend()
    ax.set_xticks(ds.iteration.values)  # whole iterations; the first has no previous load to compare with
    ax.set_xlim(0.5, ds.iteration.values[-1] + 0.5)
    ax.set_xlabel("coupled iteration")
    ax.set_ylabel("relative change of the mean line load")
    ax.set_title("Coupled iteration of the nominal point")
    ax.grid(alpha=0.3)
    return _save(fig, outdir, "dh_convergence.png")


def summary_text(ds) -> str:
    lines = [f"double-helical planetary: {ds.attrs.get('title', '')}"]
    if "iteration" in ds.dims:
        lines.append(f"  nominal point: {ds.sizes['iteration']} coupled iterations, final residual "
                     f"{float(ds.convergence_residual[-1]):.2e} (tolerance {ds.attrs.get('coupling_tolerance')})")
    for t, label in TYPES:
        key = f"nominal_{t}_displacement_amplitude"
        if key in ds.attrs:
            lines.append(f"  {label}: displacement amplitude {ds.attrs[key] * 1e6:.3f} µm, acceleration "
                         f"{ds.attrs[f'nominal_{t}_acceleration_amplitude']:.1f} m/s²")
    if "wear_step" in ds.dims:
        lines.append(f"  wear after {float(ds.wear_cycles[-1]) / 1e6:.2f} M sun revolutions: largest depth "
                     + ", ".join(f"{f} {float(ds[f'wear_depth_{f}'][-1].max()) * 1e6:.3f} µm"
                                 for f in ("sun", "planet_sun_side", "planet_ring_side", "ring")))
    return "\n".join(lines)
