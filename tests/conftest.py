"""Helpers shared by the test tiers."""

import pytest


def _key_paths(node, here=()):
    """Every key path of a parsed YAML tree: () first, then ('a',), ('a', 0), …"""
    yield here
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _key_paths(v, (*here, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _key_paths(v, (*here, i))


@pytest.fixture(scope="session")
def key_paths():
    """The function that lists a YAML tree's key paths (for damaging files at random)."""
    return _key_paths
