# pre-commit install   (then every commit is linted and formatted as CI checks it)
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff-check
        args: [--fix]
      - id: ruff-format
  - repo: local
    hooks:
      - id: layers
        name: imports walk down the layers
        entry: .venv/bin/python -m pytest -q tests/test_layers.py
        language: system
        pass_filenames: false
        files: ^src/
