#!/usr/bin/python3
"""Write a small synthetic normal-year forcing set for floes' default basin.

Two CF-1.8 netCDF files, noleap calendar, one year (a "normal year" to be repeated with
forcing.files.*.cyclic: true):

  normal_year_atmosphere.nc  6-hourly (--atm-hours) on a coarse regular lat/lon grid
                             covering the basin (or on floes' grid with --atm-grid grid):
                             uas, vas  travelling cyclones over a mean westerly, m s-1
                             tas       seasonal cycle (-37 C in late January, -3 C in late
                                       July) plus a warm anomaly in the cyclones, K
                             huss      90 % of saturation over ice, 1 (kg kg-1)
                             rsds      daily-mean insolation at the top of the atmosphere
                                       times a transmissivity of 0.55, W m-2
                             rlds      eps sigma tas^4, eps 0.75 clear to 0.95 in cyclones, W m-2
                             prsn      snowfall (tas < 0 C), kg m-2 s-1
                             prra      rainfall (tas >= 0 C), mm day-1 (a water-depth rate:
                                       floes converts it as water equivalent)
                             psl       1013.25 hPa minus the cyclone depressions, Pa
  normal_year_ocean.nc       monthly (mid-month) on floes' grid (dims y, x in m):
                             zos       an anticyclonic dome of sea surface height, m
                             uo, vo    its geostrophic current, m s-1
                             tos       -1.8 C in winter, up to +0.5 C in summer, degC
                             sos       32 to 34 (north to south), 0.001

The default grid is that of configs/default.yaml: 50 x 50 cells of 20 km, plane projection
labelled at 75 N, 0 E about (pole_x, pole_y) = (500 km, 500 km), with lat/lon from
lat = lat0 + (y - pole_y) / R, lon = lon0 + (x - pole_x) / (R cos lat0) (degrees).

Usage: /usr/bin/python3 forcing/make_normal_year.py --out DIR [--atm-grid latlon|grid]
"""
import argparse
import os

import numpy as np
import xarray as xr

EARTH_RADIUS = 6.371e6  # m, as floes' constants::kEarthRadius
OMEGA = 7.292e-5  # s-1
G = 9.80616  # m s-2
SIGMA = 5.670374e-8  # W m-2 K-4
SOLAR_CONSTANT = 1361.0  # W m-2
T0 = 273.15  # K


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", default=".", help="output folder")
    p.add_argument("--nx", type=int, default=50)
    p.add_argument("--ny", type=int, default=50)
    p.add_argument("--dx", type=float, default=20e3, help="cell size, m")
    p.add_argument("--pole-x", type=float, default=500e3, help="m")
    p.add_argument("--pole-y", type=float, default=500e3, help="m")
    p.add_argument("--ref-lat", type=float, default=75.0, help="degrees north")
    p.add_argument("--ref-lon", type=float, default=0.0, help="degrees east")
    p.add_argument("--year", type=int, default=2000)
    p.add_argument("--atm-hours", type=float, default=6.0, help="atmosphere time step, h")
    p.add_argument("--atm-grid", choices=["latlon", "grid"], default="latlon")
    p.add_argument("--dlat", type=float, default=1.0, help="lat/lon grid spacing in latitude")
    p.add_argument("--dlon", type=float, default=2.0, help="lat/lon grid spacing in longitude")
    return p.parse_args()


def plane_to_latlon(a, x, y):
    lat = a.ref_lat + np.degrees((y - a.pole_y) / EARTH_RADIUS)
    lon = a.ref_lon + np.degrees((x - a.pole_x) / (EARTH_RADIUS * np.cos(np.radians(a.ref_lat))))
    return lat, lon


def local_xy(a, lat, lon):
    """Plane position (m) of (lat, lon): the inverse of plane_to_latlon."""
    x = a.pole_x + np.radians(lon - a.ref_lon) * EARTH_RADIUS * np.cos(np.radians(a.ref_lat))
    y = a.pole_y + np.radians(lat - a.ref_lat) * EARTH_RADIUS
    return x, y


def time_coord(values_days, year):
    return xr.Variable(
        "time", values_days,
        {"units": f"days since {year:04d}-01-01 00:00:00", "calendar": "noleap",
         "standard_name": "time", "axis": "T"})


def saturation_humidity_ice(t, p):
    """Specific humidity at saturation over ice (Buck 1981 vapour pressure), kg kg-1."""
    e = 611.15 * np.exp(22.452 * (t - T0) / (t - 0.61))
    return 0.622 * e / (p - 0.378 * e)


def daily_insolation(lat_deg, day):
    """Daily-mean top-of-atmosphere insolation (W m-2) for day of year `day` (0 = Jan 1)."""
    decl = np.radians(23.44) * np.sin(2 * np.pi * (day - 80.0) / 365.0)
    phi = np.radians(lat_deg)
    cos_h0 = np.clip(-np.tan(phi) * np.tan(decl), -1.0, 1.0)
    h0 = np.arccos(cos_h0)
    return SOLAR_CONSTANT / np.pi * (h0 * np.sin(phi) * np.sin(decl)
                                      + np.cos(phi) * np.cos(decl) * np.sin(h0))


def cyclones(a, x, y, t_days):
    """Travelling cyclones: one every 6 days, crossing the basin eastward at 8 m/s along a
    track that wanders in y. Returns (u, v, weight) with weight = exp(-r^2 / (2 L^2))."""
    period = 6.0 * 86400.0
    speed = 8.0  # m s-1
    rm = 250e3  # radius of maximum wind, m
    vmax = 15.0  # m s-1
    t = t_days * 86400.0
    phase = np.mod(t, period)
    k = np.floor(t / period)
    xc = a.pole_x - 0.5 * speed * period + speed * phase
    yc = a.pole_y + 250e3 * np.sin(1.7 * k)
    dx, dy = x - xc, y - yc
    r = np.hypot(dx, dy) + 1e-9
    vt = vmax * (r / rm) * np.exp(1.0 - r / rm)  # tangential speed, counter-clockwise (NH)
    inflow = np.radians(20.0)  # surface inflow angle
    ut, vtn = -dy / r, dx / r  # unit tangential (anticlockwise)
    ur, vr = -dx / r, -dy / r  # unit radial inward
    u = vt * (np.cos(inflow) * ut + np.sin(inflow) * ur)
    v = vt * (np.cos(inflow) * vtn + np.sin(inflow) * vr)
    w = np.exp(-0.5 * (r / rm) ** 2)
    return u, v, w


def atmosphere(a):
    nt = int(round(365 * 24 / a.atm_hours))
    days = np.arange(nt) * a.atm_hours / 24.0
    if a.atm_grid == "latlon":
        x = np.arange(a.nx + 1) * a.dx
        y = np.arange(a.ny + 1) * a.dx
        lat_e, _ = plane_to_latlon(a, x[0], y)
        _, lon_e = plane_to_latlon(a, x, y[0])
        lat = np.arange(np.floor(lat_e.min()) - a.dlat, np.ceil(lat_e.max()) + a.dlat + 1e-9, a.dlat)
        lon = np.arange(np.floor(lon_e.min()) - a.dlon, np.ceil(lon_e.max()) + a.dlon + 1e-9, a.dlon)
        lat2, lon2 = np.meshgrid(lat, lon, indexing="ij")
        px, py = local_xy(a, lat2, lon2)
        dims = ("time", "lat", "lon")
        coords = {
            "lat": xr.Variable("lat", lat, {"units": "degrees_north", "standard_name": "latitude",
                                            "axis": "Y"}),
            "lon": xr.Variable("lon", lon, {"units": "degrees_east", "standard_name": "longitude",
                                            "axis": "X"}),
        }
    else:
        xc = (np.arange(a.nx) + 0.5) * a.dx
        yc = (np.arange(a.ny) + 0.5) * a.dx
        px, py = np.meshgrid(xc, yc)
        lat2, lon2 = plane_to_latlon(a, px, py)
        dims = ("time", "y", "x")
        coords = {"x": xr.Variable("x", xc, {"units": "m", "axis": "X",
                                             "standard_name": "projection_x_coordinate"}),
                  "y": xr.Variable("y", yc, {"units": "m", "axis": "Y",
                                             "standard_name": "projection_y_coordinate"})}
    shape = (nt,) + px.shape
    uas, vas, tas, huss, rsds, rlds, prsn, prra, psl = (np.zeros(shape, np.float32) for _ in range(9))
    for n, d in enumerate(days):
        u, v, w = cyclones(a, px, py, d)
        t = 253.15 - 17.0 * np.cos(2 * np.pi * (d - 20.0) / 365.0) + 5.0 * w
        p = 101325.0 - 2500.0 * w
        uas[n] = 2.0 + u
        vas[n] = v
        tas[n] = t
        psl[n] = p
        huss[n] = 0.9 * saturation_humidity_ice(t, p)
        rsds[n] = 0.55 * (1.0 - 0.3 * w) * daily_insolation(lat2, d)
        rlds[n] = (0.75 + 0.2 * w) * SIGMA * t ** 4
        rate = (0.3 + 6.0 * w) / 86400.0  # kg m-2 s-1 (0.3 to 6.3 mm/day water equivalent)
        snow = t < T0
        prsn[n] = np.where(snow, rate, 0.0)
        prra[n] = np.where(snow, 0.0, rate * 86400.0)  # mm day-1
    def var(data, units, standard_name, long_name):
        return xr.Variable(dims, data, {"units": units, "standard_name": standard_name,
                                        "long_name": long_name})
    ds = xr.Dataset(
        {
            "uas": var(uas, "m s-1", "eastward_wind", "Eastward Near-Surface Wind"),
            "vas": var(vas, "m s-1", "northward_wind", "Northward Near-Surface Wind"),
            "tas": var(tas, "K", "air_temperature", "Near-Surface Air Temperature"),
            "huss": var(huss, "1", "specific_humidity", "Near-Surface Specific Humidity"),
            "rsds": var(rsds, "W m-2", "surface_downwelling_shortwave_flux_in_air",
                        "Surface Downwelling Shortwave Radiation"),
            "rlds": var(rlds, "W m-2", "surface_downwelling_longwave_flux_in_air",
                        "Surface Downwelling Longwave Radiation"),
            "prsn": var(prsn, "kg m-2 s-1", "snowfall_flux", "Snowfall Flux"),
            "prra": var(prra, "mm day-1", "rainfall_rate",
                        "Rainfall Rate (liquid water depth per day)"),
            "psl": var(psl, "Pa", "air_pressure_at_mean_sea_level", "Sea Level Pressure"),
        },
        coords=dict(coords, time=time_coord(days, a.year)))
    ds.attrs = {"Conventions": "CF-1.8",
                "title": "floes synthetic normal-year atmosphere for the default basin",
                "source": "forcing/make_normal_year.py",
                "comment": "instantaneous values every %g h; repeat with cyclic: true" % a.atm_hours}
    return ds


def ocean(a):
    month_days = np.array([31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31], float)
    starts = np.concatenate([[0.0], np.cumsum(month_days)[:-1]])
    days = starts + 0.5 * month_days  # mid-month
    xc = (np.arange(a.nx) + 0.5) * a.dx
    yc = (np.arange(a.ny) + 0.5) * a.dx
    px, py = np.meshgrid(xc, yc)
    lat2, lon2 = plane_to_latlon(a, px, py)
    f = 2 * OMEGA * np.sin(np.radians(lat2))
    L = 200e3  # m, dome radius
    xd, yd = a.pole_x, a.pole_y
    r2 = (px - xd) ** 2 + (py - yd) ** 2
    shape = (len(days),) + px.shape
    zos, uo, vo, tos, sos = (np.zeros(shape, np.float64) for _ in range(5))
    for n, d in enumerate(days):
        season = np.cos(2 * np.pi * (d - 45.0) / 365.0)  # +1 in mid-February
        h0 = 0.15 + 0.05 * season  # m
        h = h0 * np.exp(-0.5 * r2 / L ** 2)
        dhdx = -h * (px - xd) / L ** 2
        dhdy = -h * (py - yd) / L ** 2
        zos[n] = h
        uo[n] = -G / f * dhdy  # geostrophic: f k x u = -g grad h
        vo[n] = G / f * dhdx
        tos[n] = np.maximum(-1.8, -1.8 + 2.3 * np.maximum(0.0, -season))
        sos[n] = 34.0 - 2.0 * py / (a.ny * a.dx)
    dims = ("time", "y", "x")

    def var(data, units, standard_name, long_name):
        return xr.Variable(dims, data, {"units": units, "standard_name": standard_name,
                                        "long_name": long_name, "coordinates": "lat lon"})
    ds = xr.Dataset(
        {
            "zos": var(zos, "m", "sea_surface_height_above_geoid", "Sea Surface Height"),
            "uo": var(uo, "m s-1", "sea_water_x_velocity", "Surface Current along x (east)"),
            "vo": var(vo, "m s-1", "sea_water_y_velocity", "Surface Current along y (north)"),
            "tos": var(tos, "degC", "sea_surface_temperature", "Sea Surface Temperature"),
            "sos": var(sos, "0.001", "sea_surface_salinity", "Sea Surface Salinity"),
        },
        coords={
            "time": time_coord(days, a.year),
            "x": xr.Variable("x", xc, {"units": "m", "axis": "X",
                                       "standard_name": "projection_x_coordinate"}),
            "y": xr.Variable("y", yc, {"units": "m", "axis": "Y",
                                       "standard_name": "projection_y_coordinate"}),
            "lat": xr.Variable(("y", "x"), lat2, {"units": "degrees_north",
                                                  "standard_name": "latitude"}),
            "lon": xr.Variable(("y", "x"), lon2, {"units": "degrees_east",
                                                  "standard_name": "longitude"}),
        })
    ds.attrs = {"Conventions": "CF-1.8",
                "title": "floes synthetic normal-year ocean for the default basin",
                "source": "forcing/make_normal_year.py",
                "comment": "monthly means at mid-month; geostrophic currents of zos; "
                           "repeat with cyclic: true"}
    return ds


def write(ds, path):
    enc = {v: {"zlib": True, "complevel": 1, "_FillValue": None} for v in ds.data_vars}
    for c in ds.coords:
        enc[c] = {"_FillValue": None}
    tmp = path + ".tmp"
    ds.to_netcdf(tmp, format="NETCDF4", encoding=enc, unlimited_dims=["time"])
    os.replace(tmp, path)


def main():
    a = parse_args()
    os.makedirs(a.out, exist_ok=True)
    atm = os.path.join(a.out, "normal_year_atmosphere.nc")
    ocn = os.path.join(a.out, "normal_year_ocean.nc")
    write(atmosphere(a), atm)
    write(ocean(a), ocn)
    print(atm)
    print(ocn)


if __name__ == "__main__":
    main()
