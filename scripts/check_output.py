#!/usr/bin/python3
"""Check a floes history file: SIMIP names, units, standard names, dimensions, time bounds,
and that the global ice area equals the element total.

usage: check_output.py HISTORY.nc [--element-area M2] [--elements ELEMENTS.nc]

The global ice area siarean (+ siareas) in 1e6 km2 must equal
  (element ice area - area clipped by the 100 % cap) / 1e12
where the element area is --element-area (m2) when given, else the file's
floes_element_area series (or global attribute), and the clipped area is the file's floes_clipped_area (0 if absent).
It must also equal sum(siconc/100 * areacello) recomputed from the gridded field.
Exit status 0 when every check passes, 1 otherwise (each failure is printed).
"""
import argparse
import sys

import numpy as np
import xarray as xr

# name: (units, standard_name); None standard name = not checked
SIMIP = {
    "siconc": ("%", "sea_ice_area_fraction"),
    "sithick": ("m", "sea_ice_thickness"),
    "sivol": ("m", "sea_ice_thickness"),
    "simass": ("kg m-2", "sea_ice_amount"),
    "sisnthick": ("m", "surface_snow_thickness"),
    "siu": ("m s-1", "sea_ice_x_velocity"),
    "siv": ("m s-1", "sea_ice_y_velocity"),
    "sispeed": ("m s-1", "sea_ice_speed"),
    "sistrxdtop": ("N m-2", "surface_downward_x_stress"),
    "sistrydtop": ("N m-2", "surface_downward_y_stress"),
    "sistrxubot": ("N m-2", "upward_x_stress_at_sea_ice_base"),
    "sistryubot": ("N m-2", "upward_y_stress_at_sea_ice_base"),
    "sidivvel": ("s-1", "divergence_of_sea_ice_velocity"),
    "sicompstren": ("N m-1", "compressive_strength_of_sea_ice"),
    "sitemptop": ("K", "sea_ice_surface_temperature"),
    "sidmassgrowthbot": ("kg m-2 s-1",
                         "tendency_of_sea_ice_amount_due_to_congelation_ice_accumulation"),
    "sidmassgrowthwat": ("kg m-2 s-1",
                         "tendency_of_sea_ice_amount_due_to_frazil_ice_accumulation_in_leads"),
    "sidmassmelttop": ("kg m-2 s-1", "tendency_of_sea_ice_amount_due_to_surface_melting"),
    "sidmassmeltbot": ("kg m-2 s-1", "tendency_of_sea_ice_amount_due_to_basal_melting"),
    "sidmasslat": ("kg m-2 s-1", "tendency_of_sea_ice_amount_due_to_lateral_melting"),
    "sidmasssi": ("kg m-2 s-1",
                  "tendency_of_sea_ice_amount_due_to_conversion_of_snow_to_sea_ice"),
}
SERIES = {
    "siarean": ("1e6 km2", "sea_ice_area"),
    "siareas": ("1e6 km2", "sea_ice_area"),
    "sivoln": ("1e3 km3", "sea_ice_volume"),
    "sivols": ("1e3 km3", "sea_ice_volume"),
    "siextentn": ("1e6 km2", "sea_ice_extent"),
    "siextents": ("1e6 km2", "sea_ice_extent"),
}
REQUIRED = ["siconc", "sithick", "sivol", "simass", "siu", "siv", "sispeed", "siarean", "sivoln",
            "siextentn"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--element-area", type=float, default=None,
                    help="total element ice area in m2 (default: the file's floes_element_area)")
    ap.add_argument("--elements", default=None, help="element snapshot file to check as well")
    ap.add_argument("--rtol", type=float, default=1e-9)
    a = ap.parse_args()
    errors = []

    def fail(msg):
        errors.append(msg)
        print("FAIL:", msg)

    ds = xr.open_dataset(a.file)
    attrs = ds.attrs
    for g in ("Conventions", "title", "source", "floes_version", "config"):
        if g not in attrs:
            fail(f"global attribute '{g}' missing")
    if not str(attrs.get("Conventions", "")).startswith("CF-1.8"):
        fail(f"Conventions is '{attrs.get('Conventions')}', expected CF-1.8")
    for v in ("lat", "lon", "x", "y", "areacello", "mask"):
        if v not in ds.variables:
            fail(f"coordinate/grid variable '{v}' missing")
    for name in REQUIRED:
        if name not in ds.variables:
            fail(f"variable '{name}' missing")
    mean_mode = "time_bnds" in ds.variables
    for name, (units, std) in {**SIMIP, **SERIES}.items():
        if name not in ds.variables:
            continue
        v = ds[name]
        if v.attrs.get("units") != units:
            fail(f"{name}: units '{v.attrs.get('units')}', expected '{units}'")
        if v.attrs.get("standard_name") != std:
            fail(f"{name}: standard_name '{v.attrs.get('standard_name')}', expected '{std}'")
        want_dims = ("time",) if name in SERIES else ("time", "y", "x")
        if v.dims != want_dims:
            fail(f"{name}: dimensions {v.dims}, expected {want_dims}")
        cm = v.attrs.get("cell_methods", "")
        if mean_mode and "time: mean" not in cm:
            fail(f"{name}: cell_methods '{cm}' lacks 'time: mean'")
    if mean_mode:
        tb = ds["time_bnds"].values
        t = ds["time"].values
        if tb.shape != (t.size, 2):
            fail(f"time_bnds has shape {tb.shape}, expected ({t.size}, 2)")
        elif not np.all(tb[:, 0] <= t) or not np.all(t <= tb[:, 1]):
            fail("time values are not inside their time_bnds")
    if "siconc" in ds:
        c = ds["siconc"].values
        if np.nanmin(c) < 0 or np.nanmax(c) > 100 + 1e-4:
            fail(f"siconc outside [0, 100] %: {np.nanmin(c)} .. {np.nanmax(c)}")

    # Global ice area against the element total, and against the gridded field itself.
    if "siarean" in ds:
        area = ds["siarean"].values.astype(float)
        if "siareas" in ds:
            area = area + ds["siareas"].values
        if a.element_area is not None:
            elem = np.full(area.shape, a.element_area)
        elif "floes_element_area" in ds:
            elem = ds["floes_element_area"].values
        elif "floes_element_area" in attrs:  # a global attribute (m2)
            elem = np.full(area.shape, float(attrs["floes_element_area"]))
        else:
            elem = None
            fail("no element total: pass --element-area or write floes_element_area")
        clipped = ds["floes_clipped_area"].values if "floes_clipped_area" in ds else 0.0
        if elem is not None:
            expect = (elem - clipped) * 1e-12
            err = np.max(np.abs(area - expect) / np.maximum(np.abs(expect), 1e-300))
            print(f"siarean vs element total: max relative difference {err:.3e}")
            if not err <= a.rtol:
                fail(f"siarean differs from the element total by {err:.3e} (tolerance {a.rtol})")
        if "siconc" in ds and "areacello" in ds:
            grid_total = (ds["siconc"].fillna(0) / 100 * ds["areacello"]).sum(("y", "x")).values
            err = np.max(np.abs(grid_total * 1e-12 - area) / np.maximum(area, 1e-300))
            print(f"siarean vs sum(siconc * areacello): max relative difference {err:.3e}")
            if not err <= 1e-5:  # siconc is stored as float32
                fail(f"siarean differs from sum(siconc/100 areacello) by {err:.3e}")

    if a.elements:
        es = xr.open_dataset(a.elements)
        for v in ("time", "element_count", "id", "x", "y", "r", "thickness", "u", "v",
                  "bond_count"):
            if v not in es.variables:
                fail(f"{a.elements}: variable '{v}' missing")
        if "element_count" in es and "id" in es:
            if int(es["element_count"].sum()) != es.sizes["element"]:
                fail(f"{a.elements}: sum(element_count) != size of dimension element")
            if es["element_count"].attrs.get("sample_dimension") != "element":
                fail(f"{a.elements}: element_count lacks sample_dimension = 'element'")

    if errors:
        print(f"{a.file}: {len(errors)} check(s) failed")
        return 1
    print(f"{a.file}: OK ({len(ds.time)} records, {len([v for v in ds.data_vars])} variables)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
