"""The checked-in kernels are exactly what the generator emits today."""

from pathlib import Path

import pytest

pytest.importorskip("sympy")

from codegen import generate_mortar_line2  # noqa: E402

OUT = Path(generate_mortar_line2.OUT)


def test_generated_kernels_are_up_to_date():
    for name, text in generate_mortar_line2.generate().items():
        checked_in = (OUT / name).read_text()
        assert checked_in == text, (
            f"{name} differs from the generator output; run {generate_mortar_line2.COMMAND}"
        )


def test_header_names_generator_and_hash():
    text = (OUT / "mortar_line2.py").read_text()
    assert "DO NOT EDIT" in text
    assert generate_mortar_line2.GENERATOR in text
    assert "Generator source hash:" in text
