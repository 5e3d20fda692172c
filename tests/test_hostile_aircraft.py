"""Hostile input to ``aapf-aircraft``: a downloaded model that reaches outside its folder, a
declaration rewritten on a full disk, two ``new`` of one name, model files that are not XML,
and the names every subcommand takes. Each case ends in one line naming the field or file and
the value, a non-zero exit, and nothing written outside the new aircraft's staging folder."""

from __future__ import annotations

import errno
import hashlib
import io
import os
import shutil
from pathlib import Path
from types import SimpleNamespace

import pytest

from harness.cli.aircraft import main

ROOT = Path(__file__).resolve().parents[1]


def _package() -> Path:
    from harness.backends.jsbsim import package_root

    return package_root()


def _tree(base: Path) -> dict[str, str]:
    """Every file and link under ``base`` with a hash of what it is (a link: its target)."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(base):
        for entry in dirnames + filenames:
            p = Path(dirpath) / entry
            if p.is_symlink():
                out[str(p.relative_to(base))] = "-> " + os.readlink(p)
            elif p.is_file():
                out[str(p.relative_to(base))] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


@pytest.fixture
def project(tmp_path, monkeypatch):
    """A copy of the project's aircraft/ as AAPF_ROOT, the envelope's trims stubbed to fail
    fast (a `new` that gets that far has written its folder; the stub is not the subject)."""
    import harness.airframes.envelope as envelope

    def nowhere(*args, **kwargs):
        raise envelope.EnvelopeError("stubbed: no trims in this test")

    root = tmp_path / "root"
    shutil.copytree(ROOT / "aircraft", root / "aircraft")
    monkeypatch.setenv("AAPF_ROOT", str(root))
    monkeypatch.setattr(envelope, "find_envelope", nowhere)
    return root


def _cub_model(folder: Path, name: str = "evil") -> Path:
    """The jsbsim package's J3Cub copied as ``folder/name/name.xml`` with its Engines/ and Systems/."""
    src = _package() / "aircraft" / "J3Cub"
    dest = folder / name
    shutil.copytree(src, dest)
    (dest / "J3Cub.xml").rename(dest / f"{name}.xml")
    return dest / f"{name}.xml"


def _one_line(capsys, needle: str) -> str:
    err = capsys.readouterr().err
    assert err.startswith("aapf-aircraft: error: ") and err.count("\n") == 1, err
    assert needle in err and "Traceback" not in err, err
    return err


# --- cause 1: a model's files reach outside its folder -----------------------------------------


def _climb(model: Path, project: Path) -> str:
    """A reference from the model's folder up to aircraft/zagi/zagi (the simplest escape from the folder)."""
    return os.path.relpath(project / "aircraft" / "zagi" / "zagi", model.parent)


@pytest.mark.parametrize("case", ["system_climbs", "system_absolute", "engine_climbs", "thruster_climbs",
                                  "propeller_climbs", "climbs_back_in"])
def test_a_model_reaching_out_of_its_folder_is_refused_and_writes_nothing(project, tmp_path, capsys, case):
    """On main a `<system file="../../../zagi/zagi"/>` overwrote aircraft/zagi/zagi.xml (exit 0),
    and an `<engine file="../../../zagi/Engines/...">` planted a file in aircraft/zagi/Engines/
    (the staging copy sits three folders below aircraft/); now every such reference is refused
    before anything is copied, and no file anywhere under the test's folder changes."""
    if case == "engine_climbs":  # a model three below a folder that holds zagi/Engines/ of its own
        model = _cub_model(tmp_path / "models" / "x" / "y")
        shutil.copytree(model.parent / "Engines", tmp_path / "models" / "zagi" / "Engines")
    else:  # three below aircraft/: ../../../zagi is the shipped one
        model = _cub_model(project / "aircraft" / "a" / "b")
    text = model.read_text(encoding="utf-8")
    zagi = os.path.relpath(project / "aircraft" / "zagi" / "zagi", model.parent)
    edits = {
        "system_climbs": ('<system file="Conventional Controls.xml"/>',
                          f'<system file="Conventional Controls.xml"/>\n <system file="{zagi}"/>'),
        "system_absolute": ('<system file="Conventional Controls.xml"/>',
                            f'<system file="{model.parent / "Systems" / "Conventional Controls"}"/>'),
        "engine_climbs": ('<engine file="Continental A-65-8">',
                          '<engine file="../../../zagi/Engines/Continental A-65-8">'),
        "thruster_climbs": ('<thruster file="CM7445 MCCauley">', '<thruster file="../evil/Engines/CM7445 MCCauley">'),
        "propeller_climbs": ("<sense> 1 </sense>", f'<sense> 1 </sense><propeller file="{zagi}"/>'),
        "climbs_back_in": ('<system file="Conventional Controls.xml"/>',
                           '<system file="../evil/Systems/Conventional Controls.xml"/>'),
    }
    old, new = edits[case]
    assert old in text
    model.write_text(text.replace(old, new), encoding="utf-8")
    before = _tree(tmp_path)
    assert main(["new", "cub", "--from", str(model)]) == 2
    _one_line(capsys, "a path out of the model's folder")
    assert _tree(tmp_path) == before


@pytest.mark.parametrize("link", ["file", "folder"])
def test_a_link_in_the_model_folder_is_not_followed(project, tmp_path, capsys, link):
    """A model's Systems/ file (or the folder) that is a link to a file elsewhere: refused, so
    nothing someone else's model points at is copied into the project."""
    model = _cub_model(tmp_path / "models")
    outside = tmp_path / "outside"
    shutil.copytree(model.parent / "Systems", outside)
    if link == "file":
        (model.parent / "Systems" / "Conventional Controls.xml").unlink()
        (model.parent / "Systems" / "Conventional Controls.xml").symlink_to(outside / "Conventional Controls.xml")
    else:
        shutil.rmtree(model.parent / "Systems")
        (model.parent / "Systems").symlink_to(outside)
    before = _tree(tmp_path)
    assert main(["new", "cub", "--from", str(model)]) == 2
    _one_line(capsys, "is a link; a model's files are copied, never followed")
    assert _tree(tmp_path) == before


def test_the_plain_cub_by_path_is_still_adopted(project, tmp_path, capsys):
    """The checks refuse only what reaches out: the J3Cub by its path adopts (up to the stubbed trims)."""
    model = _cub_model(tmp_path / "models")
    assert main(["new", "cub", "--from", str(model)]) == 1  # the stub's "no envelope"
    assert "stubbed: no trims" in capsys.readouterr().err
    assert (project / "aircraft" / "cub" / "Systems" / "Conventional Controls.xml").is_file()
    assert not [p for p in (project / "aircraft").iterdir() if p.name.startswith(".")]


# --- cause 4: the model file is not a model ------------------------------------------------------

BOMB = ('<?xml version="1.0"?><!DOCTYPE l [<!ENTITY a "aaaaaaaaaa">'
        + "".join(f'<!ENTITY {chr(98 + i)} "' + f"&{chr(97 + i)};" * 10 + '">' for i in range(9))
        + "]><fdm_config>&j;</fdm_config>")
XXE = '<?xml version="1.0"?><!DOCTYPE x [<!ENTITY e SYSTEM "file:///etc/passwd">]><fdm_config>&e;</fdm_config>'


@pytest.mark.parametrize("content, needle", [
    (BOMB, "evil.xml is not a JSBSim model: not XML (limit on input amplification factor"),
    (XXE, "evil.xml is not a JSBSim model: not XML (undefined entity"),
    ("\x00\x01PK binary", "evil.xml is not a JSBSim model: not XML"),
    ("", "evil.xml is not a JSBSim model: not XML (no element found"),
    ("link", "is a link; give the model file itself"),
])
def test_a_model_file_that_is_not_a_model_is_one_line(project, tmp_path, capsys, content, needle):
    folder = tmp_path / "models" / "evil"
    folder.mkdir(parents=True)
    model = folder / "evil.xml"
    if content == "link":
        real = _cub_model(tmp_path / "elsewhere")
        model.symlink_to(real)
    else:
        model.write_text(content, encoding="utf-8")
    before = _tree(tmp_path)
    assert main(["new", "cub", "--from", str(model)]) == 2
    _one_line(capsys, needle)
    assert _tree(tmp_path) == before


def test_a_full_disk_while_new_copies_is_one_line_and_leaves_nothing(project, tmp_path, capsys, monkeypatch):
    def full(src, dst, *args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(dst))

    monkeypatch.setattr(shutil, "copyfile", full)
    before = _tree(project)
    assert main(["new", "cub", "--from", "jsbsim:J3Cub"]) == 2
    _one_line(capsys, "(No space left on device)")
    assert _tree(project) == before


# --- cause 3: new's staging folder and its claim on NAME -----------------------------------------


def test_a_second_new_of_the_same_name_is_refused_while_the_first_runs(project, capsys):
    from harness.outputs.owned import output_lock

    with output_lock(project / "aircraft" / "dup", "NAME", "aapf-aircraft new"):  # the first `new`
        assert main(["new", "dup", "--from", "jsbsim:J3Cub"]) == 2
    _one_line(capsys, "NAME: another aapf-aircraft new is writing")
    assert not (project / "aircraft" / "dup").exists()


@pytest.mark.parametrize("staging", [".dup.new", ".dup.partial-{pid}"])
def test_a_link_where_new_stages_is_never_written_through(project, tmp_path, capsys, staging):
    """On main a link at aircraft/.dup.new was followed and `new` wrote into its target; the
    staging folder is now this process's own and made with mkdir, so a link there is refused."""
    target = tmp_path / "target"
    target.mkdir()
    (project / "aircraft" / staging.format(pid=os.getpid())).symlink_to(target)
    code = main(["new", "dup", "--from", "jsbsim:J3Cub"])
    assert list(target.iterdir()) == []
    err = capsys.readouterr().err
    if "{pid}" in staging:
        assert code == 2 and "NAME: cannot create" in err and err.count("\n") == 1, err
    else:  # not ours: left alone, the aircraft built in the process's own folder
        assert code == 1 and "stubbed: no trims" in err
        assert (project / "aircraft" / "dup" / "dup.xml").is_file()


def test_a_stale_staging_folder_of_a_dead_process_is_removed(project, capsys):
    import subprocess
    import sys

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True, check=True).stdout.strip()
    stale = project / "aircraft" / f".dup.partial-{dead}"
    (stale / "aircraft").mkdir(parents=True)
    assert main(["new", "dup", "--from", "jsbsim:J3Cub"]) == 1  # the stub's "no envelope"
    assert not stale.exists() and (project / "aircraft" / "dup" / "dup.xml").is_file()


# --- cause 2: a declaration rewritten on a full disk ---------------------------------------------


def _full_disk(monkeypatch, under: Path, room: int = 2048) -> None:
    """Every file opened for writing under ``under`` takes ``room`` bytes, then ENOSPC."""
    real_open = io.open

    class Full(io.RawIOBase):
        def __init__(self, f):
            self.f, self.left = f, room

        def writable(self):
            return True

        def write(self, b):
            n = min(len(b), self.left)
            self.f.write(bytes(b[:n]))
            self.f.flush()
            self.left -= n
            if n < len(b):
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            return n

        def close(self):
            self.f.close()
            super().close()

    def opener(file, mode="r", *args, **kwargs):
        if any(m in mode for m in "wax+") and isinstance(file, (str, os.PathLike)) \
                and Path(os.path.abspath(file)).is_relative_to(under):
            raw = Full(real_open(file, "wb"))
            if "b" in mode:
                return io.BufferedWriter(raw)
            return io.TextIOWrapper(io.BufferedWriter(raw), encoding=kwargs.get("encoding") or "utf-8")
        return real_open(file, mode, *args, **kwargs)

    monkeypatch.setattr("builtins.open", opener)
    monkeypatch.setattr(io, "open", opener)


def _stub_measure(monkeypatch):
    import harness.autopilot.identify as identify
    from harness.cli.aircraft import ROWS

    def measure(name, airspeed):
        return SimpleNamespace(params={k: 0.5 for k, *_ in ROWS}, residual={"roll": 0.1, "airspeed": 0.2})

    monkeypatch.setattr(identify, "measure", measure)


def _stub_envelope(monkeypatch, project):
    import harness.airframes.envelope as envelope
    from harness.core.aircraft import load_aircraft

    env = load_aircraft("zagi", project).envelope
    monkeypatch.setattr(envelope, "find_envelope", lambda *a, **k: env)


@pytest.mark.parametrize("command", ["measure", "envelope"])
def test_a_full_disk_leaves_the_declaration_whole(project, monkeypatch, capsys, command):
    """Written in place, a full disk would leave the declaration cut at 2048 bytes and the aircraft
    unloadable; it is written to a temporary sibling and renamed."""
    from harness.core.aircraft import load_aircraft

    (_stub_measure if command == "measure" else lambda mp: _stub_envelope(mp, project))(monkeypatch)
    path = project / "aircraft" / "zagi" / "aircraft.yaml"
    before = path.read_bytes()
    _full_disk(monkeypatch, project / "aircraft")
    assert main([command, "zagi"]) == 1
    err = _one_line(capsys, "aircraft.yaml: cannot write (No space left on device); the declaration is as it was")
    assert str(path) in err
    assert path.read_bytes() == before
    assert sorted(p.name for p in path.parent.iterdir()) == ["Engines", "Systems", "aircraft.yaml", "zagi.xml"]
    assert load_aircraft("zagi", project).name == "zagi"


def test_with_room_on_the_disk_measure_writes_the_section(project, monkeypatch, capsys):
    """The same command without the full disk writes (the test above can fail)."""
    _stub_measure(monkeypatch)
    assert main(["measure", "zagi"]) == 0
    assert "roll_tau_s: 0.5" in (project / "aircraft" / "zagi" / "aircraft.yaml").read_text(encoding="utf-8")


# --- cause 10: one name check for every subcommand -----------------------------------------------


@pytest.mark.parametrize("command", ["check", "measure", "tune", "envelope"])
@pytest.mark.parametrize("name", ["..", "", "common", "zagi\n", "zagi/", "./zagi"])
def test_every_subcommand_refuses_a_name_that_is_no_aircraft(project, capsys, command, name):
    assert main([command, name]) == 2
    _one_line(capsys, f"NAME: no such aircraft in aircraft/, got {name!r}")


@pytest.mark.parametrize("name", ["cub\n", "cub\n\n", "", "common", "1cub", "a" * 65])
def test_new_refuses_a_name_with_a_trailing_newline(project, capsys, name):
    assert main(["new", name, "--from", "jsbsim:J3Cub"]) == 2
    _one_line(capsys, "NAME: a folder name of letters, digits, - and _")
    assert sorted(p.name for p in (project / "aircraft").iterdir()) == ["common", "ultrastick25e", "zagi"]
