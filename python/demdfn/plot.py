"""matplotlib figures of demdfn's objects. Every function draws into `ax` (a new figure's
Axes when None) and returns the Axes, so that figures can be restyled and combined:

    fig, (a, b) = plt.subplots(1, 2)
    demdfn.plot.coordination_map(model.coordination_map(0.9), ax=a, fractures=model.fractures)
    demdfn.plot.error_curve(model.window_sweep(), ax=b)
"""
import numpy as np


def _axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt
    return plt.figure().add_subplot()


def fractures(fracture_set, ax=None, color="white", linewidth=1.5, **kwargs):
    """The fractures of a FractureSet as line segments (m)."""
    from matplotlib.collections import LineCollection
    ax = _axes(ax)
    segments, _ = fracture_set.segments()
    lines = LineCollection(segments.reshape(-1, 2, 2), colors=color, linewidths=linewidth,
                           **kwargs)
    ax.add_collection(lines)
    ax.autoscale_view()
    ax.set_aspect("equal")
    return ax


_draw_fractures = fractures


def _hexagons(x, y, spacing):
    """The cells of a hexagonal window grid (rows horizontal): pointy-top hexagons of
    circumradius spacing / sqrt(3) about the centres, in data units."""
    angles = np.deg2rad(30.0 + 60.0 * np.arange(6))
    r = spacing / np.sqrt(3.0)
    return np.stack([np.column_stack([cx + r * np.cos(angles), cy + r * np.sin(angles)])
                     for cx, cy in zip(x, y)])


def coordination_map(cmap_object, ax=None, fractures=None, cmap="viridis", colorbar=True,
                     vmin=None, vmax=None):
    """A coordination map (demdfn.CoordinationMap): square grids as an image, hexagonal ones
    as hexagons at the window centres; undefined windows blank; the true fractures over it
    when given (a FractureSet)."""
    ax = _axes(ax)
    values = np.ma.masked_invalid(cmap_object.values)
    if cmap_object.layout == "square":
        artist = ax.imshow(values, origin="lower", extent=cmap_object.extent, cmap=cmap,
                           vmin=vmin, vmax=vmax, interpolation="nearest")
    else:
        from matplotlib.collections import PolyCollection
        artist = PolyCollection(_hexagons(cmap_object.x.ravel(), cmap_object.y.ravel(),
                                          cmap_object.spacing), cmap=cmap)
        artist.set_array(values.ravel())
        artist.set_clim(vmin, vmax)
        ax.add_collection(artist)
        ax.autoscale_view()
    if fractures is not None:
        _draw_fractures(fractures, ax=ax)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"coordination number, R_w = {cmap_object.radius * 1e3:.3g} mm")
    if colorbar:
        ax.figure.colorbar(artist, ax=ax, label="coordination number")
    return ax


def error_curve(sweep, ax=None, band=True, label=None, mark_optimal=True):
    """The error curve of a window sweep (demdfn.WindowSweep): mean DFN relative length error
    against R_w/2R, with the 10-90 % band of the grid phases' draws and the optimal windows."""
    ax = _axes(ax)
    ratios, errors = sweep.ratios, sweep.errors
    (line,) = ax.plot(ratios, errors, marker="o", label=label or "mean error")
    if band:
        draws = sweep.draws
        lo = [np.nanpercentile(d, 10) if len(d) else np.nan for d in draws]
        hi = [np.nanpercentile(d, 90) if len(d) else np.nan for d in draws]
        ax.fill_between(ratios, lo, hi, color=line.get_color(), alpha=0.25,
                        label="10-90 % of the grid phases")
    if mark_optimal:
        optimal = sweep.optimal
        k = optimal["tolerance_index"]
        ax.plot([ratios[k]], [errors[k]], "s", color="black", label="optimal (tolerance)")
    ax.set_xlabel("R_w / 2R")
    ax.set_ylabel("DFN relative length error")
    ax.legend()
    return ax


def stress_strain(source, ax=None, gauge=False, label=None):
    """The stress-strain record of a lab test: a Model with a [test], or its `curve` dict.
    `gauge`: the gauge region's strain and stress instead of the platens'."""
    ax = _axes(ax)
    curve = source.curve if hasattr(source, "curve") else source
    if curve is None:
        raise ValueError("stress_strain: the model has no [test]")
    strain = curve["gauge_axial_strain" if gauge else "axial_strain"]
    stress = curve["gauge_axial_stress" if gauge else "axial_stress"]
    ax.plot(strain, np.asarray(stress) * 1e-6, label=label)
    ax.set_xlabel("axial strain")
    ax.set_ylabel("axial stress (MPa)")
    if label:
        ax.legend()
    return ax


def model(m, ax=None, color_by="counts", fractures=True, cracks=True, cmap="viridis",
          colorbar=True):
    """The disks of a Model coloured by `color_by` ('counts': contacts per particle under the
    paper's rule, 'type', or an array per particle), with the model's fractures and its
    crack events (bond breaks: x tension, + shear)."""
    from matplotlib.collections import EllipseCollection
    ax = _axes(ax)
    p = m.particles
    if isinstance(color_by, str):
        values = m.contact_counts() if color_by == "counts" else p[color_by]
    else:
        values = np.asarray(color_by)
    d = 2.0 * np.asarray(p["radius"])
    disks = EllipseCollection(d, d, np.zeros_like(d), units="xy",
                              offsets=np.column_stack([p["x"], p["y"]]),
                              offset_transform=ax.transData, cmap=cmap)
    disks.set_array(np.asarray(values, dtype=float))
    ax.add_collection(disks)
    ax.autoscale_view()
    if fractures and len(m.fractures):
        _draw_fractures(m.fractures, ax=ax, color="red")
    if cracks:
        c = m.cracks
        for mode, marker in ((1, "x"), (2, "+")):
            sel = c["mode"] == mode
            if np.any(sel):
                ax.plot(c["x"][sel], c["y"][sel], marker, color="black", markersize=4,
                        label="tension cracks" if mode == 1 else "shear cracks")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if colorbar:
        ax.figure.colorbar(disks, ax=ax, label=color_by if isinstance(color_by, str) else "")
    return ax
