"""Reading YAML within its limits: a hostile file is refused fast, located, with exit 2."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from runner.cli import app
from runner.config.exceptions import ConfigError, YamlLimitError
from runner.config.issue_report import display_path
from runner.config.yaml_limits import YamlLimits
from runner.config.yaml_position import text_position
from runner.config.yaml_source import read_yaml

REPO = Path(__file__).resolve().parents[2]
BAD = Path(__file__).parent / "project" / "bad"
PRODUCT = REPO / "objects" / "P_A.yaml"


def validate(*args: str | Path):
    return CliRunner().invoke(app, ["validate", *map(str, args)])


def errors(result, path: Path) -> list[str]:
    """The located lines the CLI printed for `path`, without the path."""
    shown = f"{display_path(path)}:"
    lines = result.output.splitlines()
    return [line.removeprefix(shown) for line in lines if line.startswith(shown)]


def first_error(path: Path, limits: YamlLimits = YamlLimits()) -> str:
    with pytest.raises(ConfigError) as caught:
        read_yaml(path, limits)
    return str(caught.value.issues[0]).removeprefix(f"{path}:")


@pytest.mark.parametrize("name", ["alias_bomb", "large_file", "deep_nesting"])
def test_a_hostile_file_is_refused_with_one_located_error(name: str):
    # How fast it is refused is measured in bench/bench_cli.py, not here.
    result = validate(BAD / f"{name}.yaml")
    assert result.exit_code == 2, result.output
    assert len(errors(result, BAD / f"{name}.yaml")) == 1


def test_a_16_mb_file_is_refused_without_being_read(tmp_path: Path):
    path = tmp_path / "huge.yaml"
    with path.open("wb") as stream:
        stream.write(b"kind: object\n")
        stream.truncate(16 << 20)
    result = validate(path)
    assert result.exit_code == 2
    # Read, its NUL bytes would be refused as control characters; only the size is reported.
    assert errors(result, path) == [
        "1:1: file is 16777216 bytes, over the limit of 1048576 (--max-yaml-bytes)"
    ]


def test_a_real_process_refuses_the_alias_bomb_without_traceback():
    path = BAD / "alias_bomb.yaml"
    proc = subprocess.run(
        [sys.executable, "-m", "runner", "validate", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    expected = f"{display_path(path)}:10:51: junk.lol4[5]: more than the limit of 50000 nodes"
    assert expected in proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout


@pytest.mark.parametrize(
    "option, value, expected",
    [
        (
            "--max-yaml-bytes",
            "1000",
            f"1:1: file is {PRODUCT.stat().st_size} bytes, over the limit of 1000 (--max-yaml-bytes)",
        ),
        (
            "--max-yaml-depth",
            "2",
            "7:10: geometry.size[0]: nested deeper than the limit of 2 levels (--max-yaml-depth)",
        ),
        (
            "--max-yaml-nodes",
            "20",
            "10:1: com: more than the limit of 20 nodes, counting every alias expansion (--max-yaml-nodes)",
        ),
    ],
)
def test_each_limit_can_be_lowered_on_the_command_line(option: str, value: str, expected: str):
    result = validate(option, value, PRODUCT)
    assert result.exit_code == 2
    assert errors(result, PRODUCT) == [expected]


def test_raising_a_limit_lets_a_larger_file_through_to_validation():
    path = BAD / "large_file.yaml"
    result = validate("--max-yaml-bytes", str(2 << 20), path)
    assert result.exit_code == 2
    assert "3:1: geometry: missing required field 'geometry'" in errors(result, path)
    assert not any("--max-yaml-bytes" in line for line in errors(result, path))


@pytest.mark.parametrize("command", ["plan", "run"])
def test_plan_and_run_take_the_same_limits_and_stop_before_planning(command: str):
    task = REPO / "tasks" / "refill.yaml"
    result = CliRunner().invoke(app, [command, "--max-yaml-depth", "1", str(task)])
    assert result.exit_code == 2
    assert "nested deeper than the limit of 1 levels (--max-yaml-depth)" in result.output
    assert "planning" not in result.output


def test_the_depth_limit_stays_below_python_recursion():
    result = validate("--max-yaml-depth", "100000", PRODUCT)
    assert result.exit_code == 2
    assert "--max-yaml-depth" in result.output and "Traceback" not in result.output


def test_aliases_within_the_limits_read_as_before_and_locate_at_their_use(tmp_path: Path):
    path = tmp_path / "aliases.yaml"
    path.write_text(
        "base: &base {mu: 0.5, beta_A: 2e5}\nname: &n box\nlabel: *n\nproduct:\n  <<: *base\n"
    )
    src = read_yaml(path)
    assert src.data == {
        "base": {"mu": 0.5, "beta_A": 2e5},
        "name": "box",
        "label": "box",
        "product": {"mu": 0.5, "beta_A": 2e5},
    }
    assert src.position(("label",)) == (3, 8)
    assert src.duplicates == []


def test_an_alias_nested_too_deep_through_other_aliases_is_reported_at_the_alias(tmp_path: Path):
    path = tmp_path / "chain.yaml"
    path.write_text("a: &a [[[x]]]\nb: &b [[[*a]]]\nc: [[[*b]]]\n")
    assert (
        first_error(path, YamlLimits(max_depth=8))
        == "3:7: c[0][0][0]: nested deeper than the limit of 8 levels (--max-yaml-depth)"
    )


def test_a_mapping_merging_itself_is_a_self_reference(tmp_path: Path):
    path = tmp_path / "merge.yaml"
    path.write_text("base: &b\n  mu: 0.5\n  <<: *b\n")
    assert (
        first_error(path)
        == "3:7: base.<<: alias *b refers to a collection that contains it (a self-reference)"
    )


def test_a_control_character_in_a_list_names_its_item(tmp_path: Path):
    path = tmp_path / "escape.yaml"
    path.write_text('grasps:\n  - name: top\n  - {name: "side\x1b"}\n')
    assert first_error(path) == (
        "3:17: grasps[1].name: control character U+001B is not allowed in "
        'YAML; remove it or write it as "\\x1B" inside double quotes'
    )


def test_an_unprintable_character_in_an_unparsable_file_is_still_located(tmp_path: Path):
    path = tmp_path / "broken.yaml"
    path.write_text("a: [1, 2\nb: \ufffe\n")
    assert first_error(path) == (
        "2:4: character U+FFFE is not allowed in YAML; remove it or write "
        'it as "\\uFFFE" inside double quotes'
    )


def test_the_limit_error_carries_the_limit_it_crossed():
    with pytest.raises(YamlLimitError) as caught:
        read_yaml(PRODUCT, YamlLimits(max_nodes=10))
    assert (caught.value.limit, caught.value.bound) == ("max_nodes", 10)


@pytest.mark.parametrize(
    "text, position",
    [
        ("ab\ncd\x07", (2, 3)),
        ("ab\r\ncd\x07", (2, 3)),
        ("ab\rcd\x07", (2, 3)),
        ("\x07", (1, 1)),
        ("a\u2028b\x07", (2, 2)),
    ],
)
def test_a_character_position_counts_the_line_breaks_pyyaml_counts(
    text: str, position: tuple[int, int]
):
    assert text_position(text, text.index("\x07")) == position


def test_a_key_python_cannot_build_is_named_as_the_field(tmp_path: Path):
    path = tmp_path / "date_key.yaml"
    path.write_text("2024-13-45: x\n")
    assert (
        first_error(path)
        == "1:1: 2024-13-45: YAML error: cannot read '2024-13-45' as timestamp: month must be in 1..12"
    )
