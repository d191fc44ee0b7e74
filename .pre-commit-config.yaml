# pre-commit hooks: `pip install pre-commit && pre-commit install` once, then they run on every
# commit (`pre-commit run --all-files` runs them on the whole tree). The versions are the ones
# pinned in pyproject.toml's `test` extra, which tests/python/test_house.py checks with: keep them
# equal.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff-check
      - id: ruff-format
  - repo: https://github.com/pre-commit/mirrors-clang-format
    rev: v19.1.7
    hooks:
      - id: clang-format
        types_or: [c++, c]
