"""Reports: tables, plots and dataset statistics from the evaluation results."""
