"""The bounded YAML loader (uam_sim/yaml_loading.py) on every YAML a user hands in: alias
bombs and huge documents refused in one line, quoted values bounded, text fields typed."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from uam_bringup.campaign.spec import load_spec, spec_from_mapping
from uam_bringup.cli.main import main
from uam_bringup.configuration.scenario import apply_overrides, load_scenario_data
from uam_sim.params import ParameterError, quoted
from uam_sim.plant_config import load_plant_config
from uam_sim.yaml_loading import MAX_BYTES, MAX_NODES, load_yaml

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / 'config' / 'scenarios'


@pytest.fixture(autouse=True)
def repository(monkeypatch):
    monkeypatch.setenv('UAM_ROOT', str(ROOT))


def alias_bomb(levels: int = 9, width: int = 9) -> str:
    """A YAML flow value of `width`**`levels` strings written as `levels` anchors (387 million for 9 x 9)."""
    anchors = ['&a0 "lol"'] + [f'&a{i} [{", ".join([f"*a{i - 1}"] * width)}]' for i in range(1, levels)]
    return '[' + ', '.join(anchors) + f', *a{levels - 1}]'


def refused(capsys, *args: str) -> str:
    """`uam ARGS` refuses with exit 2 and one line, quickly; the line is returned."""
    start = time.monotonic()
    code = main(list(args))
    err = capsys.readouterr().err
    assert code == 2 and err.count('\n') == 1 and 'Traceback' not in err, err[:2000]
    assert time.monotonic() - start < 10 and len(err) < 400, err[:2000]
    return err


def scenario_with(tmp_path: Path, key: str, value: str) -> Path:
    """fig12_acc with `key: value` written as YAML text (a dotted key replaces its whole section)."""
    section, lines, dropping = key.split('.')[0], [], False
    for line in (SCENARIOS / 'fig12_acc.yaml').read_text().splitlines():
        dropping = line.startswith(f'{section}:') or dropping and line.startswith((' ', '#'))
        if not dropping:
            lines.append(line)
    path = tmp_path / 'bomb.yaml'
    nested = key.split('.')
    text = f'{nested[0]}: ' + ''.join('{' + part + ': ' for part in nested[1:]) + value + '}' * (len(nested) - 1)
    path.write_text('\n'.join(lines + [text]) + '\n')
    return path


@pytest.mark.parametrize('key', ['description', 'claim.note', 'plant.joint_limits.velocity'])
def test_an_alias_bomb_in_a_scenario_is_refused_in_one_line(capsys, tmp_path, key):
    path = scenario_with(tmp_path, key, alias_bomb())
    err = refused(capsys, 'run', str(path), '--in-process', '--out', str(tmp_path / 'bag'))
    assert f'uam: {path}: its aliases expand it to more than {MAX_NODES} nodes' in err


def test_an_alias_bomb_in_an_override_is_refused_naming_it(capsys, tmp_path):
    err = refused(capsys, 'run', 'fig12_acc', '--set', f'clik.kp={alias_bomb()}', '--in-process',
                  '--out', str(tmp_path / 'bag'))
    assert "uam: override 'clik.kp=[&a0" in err and '...' in err and f'more than {MAX_NODES} nodes' in err


def test_an_alias_bomb_in_a_campaign_grid_is_refused_naming_the_file(tmp_path):
    path = tmp_path / 'spec.yaml'
    path.write_text(f'name: bomb\nscenarios: [fig12_acc]\nrealizations: 1\ngrid: {{clik.kp: {alias_bomb()}}}\n')
    with pytest.raises(ParameterError, match=f'{path}: its aliases expand it to more than {MAX_NODES} nodes'):
        load_spec(path)


def test_a_recursive_alias_is_refused():
    with pytest.raises(ParameterError, match='a recursive alias'):
        load_yaml('&a [1, *a]', 'the value')


def test_aliases_within_the_bounds_still_work():
    assert load_yaml('{base: &b {kp: 1e2}, other: *b}') == {'base': {'kp': 100.0}, 'other': {'kp': 100.0}}


def test_a_document_above_the_size_bound_is_refused_unread(capsys, tmp_path):
    path = tmp_path / 'huge.yaml'
    path.write_text((SCENARIOS / 'fig12_acc.yaml').read_text() + '#' * MAX_BYTES + '\n')
    err = refused(capsys, 'run', str(path), '--in-process', '--out', str(tmp_path / 'bag'))
    assert f'{path}: more than {MAX_BYTES} bytes' in err
    plant = tmp_path / 'plant.yaml'
    plant.write_text('#' * (MAX_BYTES + 1))
    with pytest.raises(ParameterError, match=f'more than {MAX_BYTES} bytes'):
        load_plant_config(plant)
    with pytest.raises(ParameterError, match='override .*: the value: 1048577 characters, more than'):
        apply_overrides({}, ['clik.kp=' + '1' * (MAX_BYTES + 1)])


def test_a_long_value_is_quoted_by_its_beginning_only(capsys, tmp_path):
    long_text = 'x' * 100_000
    err = refused(capsys, 'run', 'fig12_acc', '--set', f'clik.kp={long_text}', '--in-process',
                  '--out', str(tmp_path / 'bag'))
    assert 'clik.kp: expected a number' in err and '...' in err
    many = json.dumps(list(range(50_000)))   # within the node bound, but no message prints it all
    err = refused(capsys, 'run', 'fig12_acc', '--set', f'plant.joint_limits.velocity={many}', '--in-process',
                  '--out', str(tmp_path / 'bag'))
    assert 'plant.joint_limits.velocity: expected 2 values' in err
    assert len(quoted(load_yaml(alias_bomb(4, 9)))) <= 83


@pytest.mark.parametrize('key, value', [('description', '42'), ('description', '[a, b]'), ('claim.text', '42'),
                                        ('claim.note', '{a: 1}')])
def test_a_text_field_of_another_type_is_refused_naming_the_key(capsys, tmp_path, key, value):
    path = scenario_with(tmp_path, key, value)
    assert f'{key}: expected text, got' in refused(capsys, 'run', str(path), '--in-process',
                                                    '--out', str(tmp_path / 'bag'))


def test_a_campaign_description_of_another_type_is_refused(capsys, tmp_path):
    with pytest.raises(ParameterError, match='description: expected text, got 42'):
        spec_from_mapping({'name': 'x', 'scenarios': ['fig12_acc'], 'realizations': 1, 'description': 42})
    # A results folder whose spec.yaml says so: `uam campaign report` gives one line, no traceback.
    (tmp_path / 'spec.yaml').write_text('name: x\nscenarios: [fig12_acc]\nrealizations: 1\ndescription: 42\n')
    (tmp_path / 'runs.jsonl').write_text('')
    assert 'description: expected text, got 42' in refused(capsys, 'campaign', 'report', str(tmp_path))


def test_every_yaml_read_goes_through_the_one_loader():
    sources = {path: path.read_text() for path in (ROOT / 'src').rglob('*.py')}
    definitions = [path.name for path, text in sources.items() if '(yaml.SafeLoader)' in text]
    assert definitions == ['yaml_loading.py']
    # run_info.py reads a bag's metadata (the bag integrity work), the one other reader left.
    readers = sorted(path.name for path, text in sources.items() if 'yaml.safe_load(' in text or 'yaml.load(' in text)
    assert readers == ['run_info.py']
    assert load_scenario_data(SCENARIOS / 'fig12_acc.yaml')['name'] == 'fig12_acc'
