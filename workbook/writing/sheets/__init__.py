"""One module per sheet kind; each exposes a builder ``build_*(ctx: BuildContext) -> None``."""
