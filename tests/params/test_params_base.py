"""truckride.params.io: a parameter file on a base (``base = "realistic"``) gives only what changes."""

import dataclasses
import hashlib

import pytest

from truckride.errors import InputError
from truckride.params import BUILTIN_SETS, load_params, load_quarter_car
from truckride.params.io import merge_tables, read_set, set_files, set_sha256


def _write(folder, name, text):
    f = folder / name
    f.write_text(text)
    return f


def test_a_full_copy_of_realistic_loads_to_exactly_the_builtin_set(tmp_path):
    f = _write(tmp_path, "copy.toml", BUILTIN_SETS["realistic"].read_text())
    assert load_params(f) == load_params("realistic")


def test_a_partial_file_changes_only_what_it_gives(tmp_path):
    f = _write(tmp_path, "soft.toml", 'base = "realistic"\n\n[seat]\nsuspension_k = 7500.0\n')
    p, r = load_params(f), load_params("realistic")
    assert p.seat.suspension_k == 7500.0 != r.seat.suspension_k
    assert p == dataclasses.replace(r, seat=dataclasses.replace(r.seat, suspension_k=7500.0))
    assert p.name == "realistic"  # name and description from the base unless the file gives them


def test_axles_merge_by_name_and_an_unknown_axle_is_refused_naming_the_known_ones(tmp_path):
    f = _write(tmp_path, "rear.toml", 'base = "realistic"\n[[axles]]\nname = "rear"\n[axles.suspension]\n'
               'damping = 31000.0\n')
    p, r = load_params(f), load_params("realistic")
    assert p.axles[1].suspension.damping == 31000.0 != r.axles[1].suspension.damping
    assert p.axles[0] == r.axles[0] and p.axles[1].tire == r.axles[1].tire and len(p.axles) == 2
    g = _write(tmp_path, "mid.toml", 'base = "realistic"\n[[axles]]\nname = "middle"\nx = 3.0\n')
    with pytest.raises(InputError, match=r"^parameter file '.*mid\.toml': \[\[axles\]\] name 'middle' is not an "
                       r"axle of the base; known axles: front, rear$"):
        load_params(g)
    h = _write(tmp_path, "noname.toml", 'base = "realistic"\n[[axles]]\nx = 3.0\n')
    with pytest.raises(InputError, match=r"\[\[axles\]\] element 0 needs a name.*known: front, rear"):
        load_params(h)


def test_a_lumped_mass_of_a_new_name_is_added_after_the_base_ones(tmp_path):
    f = _write(tmp_path, "crane.toml", 'base = "realistic"\n[[lumped]]\nname = "crane"\nmass = 800.0\nx = 2.0\n'
               '[[lumped]]\nname = "engine"\nmass = 1200.0\n')
    p, r = load_params(f), load_params("realistic")
    assert [m.name for m in p.lumped] == [m.name for m in r.lumped] + ["crane"]
    assert p.lumped[0].mass == 1200.0 and p.lumped[0].x == r.lumped[0].x


def test_plain_arrays_and_scalars_replace_tables_merge():
    base = {"a": 1, "t": {"x": 1, "y": [1, 2, 3]}, "axles": [{"name": "front", "x": 1}]}
    out = merge_tables(base, {"t": {"y": [9]}, "b": 2})
    assert out == {"a": 1, "t": {"x": 1, "y": [9]}, "axles": [{"name": "front", "x": 1}], "b": 2}
    assert base["t"]["y"] == [1, 2, 3]  # the base is not changed


def test_a_chain_of_bases_and_a_cycle(tmp_path):
    (tmp_path / "sub").mkdir()
    _write(tmp_path, "soft.toml", 'base = "realistic"\n[seat]\nsuspension_k = 7500.0\n')
    f = _write(tmp_path / "sub", "chain.toml", 'base = "../soft.toml"\n[frame]\nEI = 5.0e6\n')
    p = load_params(f)
    assert (p.seat.suspension_k, p.frame.EI) == (7500.0, 5.0e6)
    assert [x.name for x in set_files(f)] == ["chain.toml", "soft.toml", "realistic.toml"]
    _write(tmp_path, "c1.toml", 'base = "c2.toml"\n')
    _write(tmp_path, "c2.toml", 'base = "c1.toml"\n[seat]\nmass = 20.0\n')
    with pytest.raises(InputError, match=r"^parameter file '.*c1\.toml': its bases make a cycle \(.*c1\.toml -> "
                       r".*c2\.toml -> .*c1\.toml\)"):
        load_params(tmp_path / "c1.toml")
    _write(tmp_path, "self.toml", 'base = "self.toml"\n')
    with pytest.raises(InputError, match="make a cycle"):
        load_params(tmp_path / "self.toml")


def test_a_bad_base_and_a_bad_value_are_one_line_naming_the_file_and_key(tmp_path):
    for text, pattern in [('base = "nope"\n', r"'.*b\.toml': unknown base 'nope'; allowed: realistic, thesis(, [\w-]+)* or a "
                           r"\.toml file"),
                          ('base = "gone.toml"\n', r"'.*b\.toml': base 'gone\.toml' .* does not exist"),
                          ("base = 3\n", r"'.*b\.toml': base must be a string, got 3"),
                          ('base = "realistic"\n[seat]\nsuspension_k = "soft"\n',
                           r"^parameter file '.*b\.toml': seat\.suspension_k must be float, got 'soft'$"),
                          ('base = "realistic"\n[seat]\nsuspenion_k = 1.0\n', r"unknown key 'seat\.suspenion_k'")]:
        f = _write(tmp_path, "b.toml", text)
        with pytest.raises(InputError, match=pattern) as exc:
            load_params(f)
        assert "\n" not in str(exc.value)


def test_required_keys_come_from_the_base(tmp_path):
    # the partial [body] alone lacks the required 'kind': without base it is refused, on a base it is not
    body = "[body]\nmass = 9000.0\n"
    with pytest.raises(InputError, match=r"\[body\] is missing required key 'kind'"):
        load_params(_write(tmp_path, "nobase.toml", 'name = "x"\n' + body))
    assert load_params(_write(tmp_path, "on.toml", 'base = "realistic"\n' + body)).body.mass == 9000.0


def test_a_quarter_car_file_on_the_thesis_quarter_car(tmp_path):
    f = _write(tmp_path, "qc.toml", 'base = "thesis"\ndamping = 2000.0\n')
    q, t = load_quarter_car(f), load_quarter_car("thesis")
    assert q == dataclasses.replace(t, damping=2000.0) and q != t
    with pytest.raises(InputError, match="unknown base 'realistic'; allowed: thesis or a .toml file"):
        load_quarter_car(_write(tmp_path, "qv.toml", 'base = "realistic"\n'))


def test_read_set_drops_base_and_the_sha256_covers_the_chain(tmp_path):
    full = _write(tmp_path, "full.toml", BUILTIN_SETS["realistic"].read_text())
    assert set_sha256(full) == hashlib.sha256(full.read_bytes()).hexdigest()  # no base: the file's own
    f = _write(tmp_path, "p.toml", 'base = "full.toml"\n[seat]\nmass = 20.0\n')
    assert "base" not in read_set(f)
    h = set_sha256(f)
    full.write_text(full.read_text() + "\n# edited\n")
    assert set_sha256(f) != h  # an edited base changes the digest of the file built on it


def test_a_parsed_table_with_base_builds_like_the_file(tmp_path):
    from truckride.params import params_from_dict

    f = _write(tmp_path, "soft.toml", 'base = "realistic"\n[seat]\nsuspension_k = 7500.0\n')
    assert params_from_dict({"base": "realistic", "seat": {"suspension_k": 7500.0}}) == load_params(f)
    # a file base of a table is taken beside its source file
    assert params_from_dict({"base": "soft.toml"}, source=str(f)) == load_params(f)
