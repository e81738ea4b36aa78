"""Writing a workbook: the layout and its ledger, the sheet builders, reproducible and stamped bytes."""
