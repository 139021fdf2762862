"""The one exception type that means "the user gave us bad input" (exit code 2)."""


class InputError(Exception):
    """Bad arguments, config or artifacts.

    The message is a single line naming the file, flag or key at fault and what
    to do about it; the CLI prints it as ``error: <message>`` and exits 2.
    """
