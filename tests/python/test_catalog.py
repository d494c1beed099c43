"""usvtrack.keys() and usvtrack.controllers() hold what `usvtrack keys` and `usvtrack list` print."""
import usvtrack
from conftest import cli


def test_keys_format_to_the_output_of_usvtrack_keys():
    done = cli("keys")
    assert done.returncode == 0, done.stderr
    lines = []
    for k in usvtrack.keys():
        unit = f" [{k['unit']}]" if k["unit"] else ""
        lines += [f"{k['key']} = {k['default']}", f"    {k['description']}{unit}", f"    allowed: {k['allowed']}"]
        if k["acts_when"]:
            lines.append(f"    acts only with {k['acts_when']}")
    assert "\n".join(lines) + "\n" == done.stdout


def test_keys_say_when_they_act():
    keys = {k["key"]: k for k in usvtrack.keys()}
    assert keys["simulation.duration"]["acts_when"] == ""
    assert "saturation.enabled = true" in keys["ftsmc.anti_windup"]["acts_when"]
    assert keys["reference.radius"]["acts_when"] == "reference.type = circle"


def listed(kind):
    """name -> summary of one kind of `usvtrack list`."""
    done = cli("list")
    assert done.returncode == 0, done.stderr
    out, current = {}, None
    for line in done.stdout.splitlines():
        if not line.startswith("  "):
            current = line.rstrip(":")
        elif current == kind:
            name, summary = line.strip().split("  ", 1)
            out[name] = summary
    return out


def test_the_registries_are_those_of_usvtrack_list():
    assert usvtrack.controllers() == listed("controllers")
    assert usvtrack.disturbances() == listed("disturbances")
    assert usvtrack.references() == listed("references")
    assert usvtrack.vessel_models() == listed("vessel models")
    assert "pt-ntsmc" in usvtrack.controllers()
