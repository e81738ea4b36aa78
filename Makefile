PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: workbook test lint bench docs golden clean

$(BIN)/compass-workbook: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[test]'
	touch $@

## Build the thesis workbook (thesis-2008.xlsx) from templates/thesis-2008.toml
workbook: $(BIN)/compass-workbook
	$(BIN)/compass-workbook build --force

## Run lint and the whole test suite (LibreOffice cross-checks included when soffice is present)
test: $(BIN)/compass-workbook
	$(BIN)/ruff check compass workbook tests bench tools
	$(BIN)/pytest -q -p no:cacheprovider

lint: $(BIN)/compass-workbook
	$(BIN)/ruff check compass workbook tests bench tools

## Regenerate the generated parts of docs/: the errata and the command-line option lists
docs: $(BIN)/compass-workbook
	$(BIN)/python tools/render_errata.py
	$(BIN)/python tools/render_cli_doc.py

## Rewrite tests/golden/ (normalised workbook XML, ledger, manifest) after an intended change; review the diff
golden: $(BIN)/compass-workbook
	$(BIN)/python tools/golden.py

## Benchmarks: print figures, compare with bare openpyxl in the same run
bench: $(BIN)/compass-workbook
	$(BIN)/python bench/bench_build.py
	$(BIN)/python bench/bench_class.py --large 3000
	$(BIN)/python bench/bench_generate.py
	$(BIN)/python bench/bench_cli.py
	$(BIN)/python bench/bench_recalc.py

clean:
	rm -rf $(VENV) *.egg-info .pytest_cache thesis-2008.xlsx
