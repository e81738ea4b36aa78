"""The Excel layer of compass-workbook: sheets, ledger, class workflow, verification."""

import os as _os

# openpyxl chooses its XML library when it is first imported: lxml whenever lxml is
# installed. Through lxml it parses a student's parts without defusedxml and writes other
# bytes than the reproducible ones (golden files, stamped exercises). The package always
# runs openpyxl on the standard library; `workbook.reading.untrusted.require_defused_xml` refuses
# to open a submission if openpyxl was imported through lxml before this (docs/security.md).
_os.environ["OPENPYXL_LXML"] = "False"
