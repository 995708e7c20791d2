class LucentError(RuntimeError):
    """A failure with a message meant for the user (shown by the engine's report)."""
