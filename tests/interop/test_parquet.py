"""mrsim's Parquet results read by pyarrow and pandas (issue 19): the same columns and bit-equal
values as the CSV of the same run, typed columns, the exact tick of each row, and the system,
tick and each column's unit, component and variable in the file metadata (docs/mrsim.md,
"Results files")."""
import csv
import json
import struct
import subprocess
from fractions import Fraction

import pyarrow as pa
import pyarrow.parquet as pq
import pandas as pd
import pytest


def bits(x: float) -> int:
    return struct.unpack("<q", struct.pack("<d", x))[0]


def run(mrsim, *args, check=True):
    r = subprocess.run([str(mrsim), "run", *map(str, args)], capture_output=True, text=True,
                       timeout=300)
    if check:
        assert r.returncode == 0, r.stdout + r.stderr
    return r


def csv_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [list(c) for c in zip(*rows[1:])]


@pytest.mark.parametrize("system,stop", [("robotenis", 2.0), ("observers", 2.0)])
def test_parquet_has_the_csv_values_bit_for_bit(fmu_dir, mrsim, tmp_path, system, stop):
    ssp = fmu_dir / f"{system}.ssp"
    run(mrsim, ssp, "--stop", stop, "--out", tmp_path / "r.csv")
    run(mrsim, ssp, "--stop", stop, "--out", tmp_path / "r.parquet")
    header, columns = csv_columns(tmp_path / "r.csv")

    table = pq.read_table(tmp_path / "r.parquet")
    assert table.column_names == ["time", "tick", *header[1:]]
    assert table.num_rows == len(columns[0]) > 100
    schema = table.schema
    assert schema.field("time").type == pa.float64()
    assert schema.field("tick").type == pa.int64()
    # File-level key-value metadata: pyarrow shows it as the schema's metadata too.
    file_meta = pq.read_metadata(tmp_path / "r.parquet").metadata
    meta = {k.decode(): v.decode() for k, v in file_meta.items()}
    assert {k.decode(): v.decode() for k, v in schema.metadata.items()} == meta
    assert meta["mrsim.system"] == system
    tick = Fraction(meta["mrsim.tick"])
    start = Fraction(meta["mrsim.start"])
    described = {c["name"]: c for c in json.loads(meta["mrsim.columns"])}
    assert list(described) == header[1:]

    frame = pd.read_parquet(tmp_path / "r.parquet")
    assert list(frame.columns) == table.column_names
    times = frame["time"].to_numpy()
    for k, t in zip(frame["tick"].to_numpy().tolist(), times.tolist()):
        # The exact instant, rounded once, is the recorded time.
        assert bits(float(start + k * tick)) == bits(t)
    units = 0
    for name, text in zip(header, columns):
        field = schema.field(name)
        values = frame[name].to_numpy().tolist()
        if name != "time":
            comp, var = name.split(".", 1)
            d = described[name]
            assert (d["component"], d["variable"]) == (comp, var), name
            units += d["unit"] is not None
            expected_type = {"Real": pa.float64(), "Integer": pa.int32(), "Boolean": pa.bool_()}
            assert field.type == expected_type[d["type"]], name
        if field.type == pa.float64():
            assert [bits(float(x)) for x in text] == [bits(v) for v in values], name
        elif field.type == pa.int32():
            assert [int(x) for x in text] == values, name
        elif field.type == pa.bool_():
            assert [x == "1" for x in text] == values, name
        else:
            pytest.fail(f"{name}: unexpected type {field.type}")
    assert units > 0, "no column carries its unit"
    print(f"{system}: {table.num_rows} rows x {table.num_columns} columns equal the CSV's; "
          f"{units} columns with units; Parquet {(tmp_path / 'r.parquet').stat().st_size} bytes, "
          f"CSV {(tmp_path / 'r.csv').stat().st_size} bytes")


def test_plot_reads_parquet_with_its_units(fmu_dir, mrsim, tmp_path):
    ssp = fmu_dir / "robotenis.ssp"
    run(mrsim, ssp, "--stop", "0.2", "--out", tmp_path / "r.parquet")
    r = subprocess.run([str(mrsim), "plot", str(tmp_path / "r.parquet"), "--signals", "delta.P[*]",
                        "--out", str(tmp_path / "p.html")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    html = (tmp_path / "p.html").read_text()
    # One panel per component and unit, as the run's own report: the unit came from the file.
    assert "delta [m]" in html and html.count('"values":') == 3, html[:2000]


def test_bad_results_paths_are_one_line_exit_2(fmu_dir, mrsim, tmp_path):
    ssp = fmu_dir / "observers.ssp"
    for out, expect in [(tmp_path / "r.xlsx", "unknown results format `.xlsx`"),
                        (tmp_path / "no" / "dir" / "r.parquet", "cannot write")]:
        r = run(mrsim, ssp, "--stop", "0.1", "--out", out, check=False)
        assert r.returncode == 2, r.stderr
        lines = r.stderr.strip().splitlines()
        errors = [line for line in lines if line.startswith("mrsim: error:")]
        assert len(errors) == 1 and expect in errors[0], r.stderr
        assert "panicked" not in r.stderr
    # --format wins over the extension.
    run(mrsim, ssp, "--stop", "0.1", "--format", "parquet", "--out", tmp_path / "r.dat")
    assert pq.read_table(tmp_path / "r.dat").num_rows > 0
