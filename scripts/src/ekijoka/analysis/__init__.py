"""What a finished run measured: the analyses behind `ekijoka block`, `repose`, `seepage`, `foam-error` and the stability suite."""
