"""The checked-in kernels are exactly what the generators emit today."""

from pathlib import Path

import pytest

pytest.importorskip("sympy")

from codegen import (  # noqa: E402
    generate_mortar_facet3,
    generate_mortar_line2,
    generate_mortar_line3,
    generate_mortar_quadratic3,
    generate_smooth_facet3,
    generate_smooth_line2,
)

GENERATORS = [generate_mortar_line2, generate_mortar_facet3, generate_smooth_line2,
              generate_smooth_facet3, generate_mortar_line3,
              generate_mortar_quadratic3]  # fmt: skip


@pytest.mark.parametrize("gen", GENERATORS, ids=lambda g: g.__name__.rsplit(".", 1)[-1])
def test_generated_kernels_are_up_to_date(gen):
    out = Path(gen.OUT)
    for name, text in gen.generate().items():
        checked_in = (out / name).read_text()
        assert checked_in == text, f"{name} differs from the generator output; run {gen.COMMAND}"


@pytest.mark.parametrize("gen", GENERATORS, ids=lambda g: g.__name__.rsplit(".", 1)[-1])
def test_header_names_generator_and_hash(gen):
    for name in gen.generate():
        text = (Path(gen.OUT) / name).read_text()
        assert "DO NOT EDIT" in text
        assert gen.GENERATOR in text
        assert "Generator source hash:" in text
