"""The exceptions of the rescue package."""


class InputError(ValueError):
    """Bad input: a scenario, campaign or graph file, a dict, or an argument.

    The message is the command line's one line (``rescue`` prints it after "rescue: ")
    and the attributes give its parts:

    file
        the file (or "<dict>", or the function for an argument, such as "rescue.run");
    path
        the place in it: a JSON path such as ``network.modes[1].edges[3]``, or the
        argument's name;
    expected
        what was expected there (and what was found).
    """

    def __init__(self, message: str, file: str = "", path: str = "", expected: str = ""):
        super().__init__(message)
        self.file = file
        self.path = path
        self.expected = expected


class ScenarioWarning(UserWarning):
    """Valid but suspicious input (docs/scenario.md, "Warnings"): a dwell or period longer
    than the horizon, an attack that never starts, a threshold within the noise. The
    scenario loads and runs as given. The text is the command line's line after
    "warning: "; the attributes give its parts: ``file``, ``path`` (the JSON path) and
    ``message`` (what and why).
    """

    def __init__(self, text: str, file: str = "", path: str = "", message: str = ""):
        super().__init__(text)
        self.file = file
        self.path = path
        self.message = message


class RunError(RuntimeError):
    """The run failed numerically (a non-finite state): the message names the time and the
    last event. The command line's exit status 1."""


def input_error(file: str, path: str, expected: str) -> InputError:
    """An InputError raised on the Python side, worded as the C++ side words them."""
    return InputError(f"{file or '<input>'}{': ' + path if path else ''}: {expected}", file, path, expected)


# ---- arguments, checked before any work, worded as the command line words its options ----


def integer(value, where: str, name: str, lo=None, hi=None) -> int:
    """value as an int, or InputError(where, name, ...): no bool, no float, no string."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise input_error(where, name, f"expected an integer, got {value!r}")
    value = int(value)
    if lo is None and hi is None:  # what the C++ side holds (an int)
        lo, hi = -(2**31), 2**31 - 1
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise input_error(where, name, f"expected an integer in {lo}..{hi}, got {value}")
    return value


def number(value, where: str, name: str) -> float:
    """value as a float, or InputError: no bool, no string."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise input_error(where, name, f"expected a number, got {value!r}")
    return float(value)


def flag(value, where: str, name: str) -> bool:
    import numpy as np

    if not isinstance(value, (bool, np.bool_)):
        raise input_error(where, name, f"expected True or False, got {value!r}")
    return bool(value)


def integers(values, where: str, name: str) -> list:
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise input_error(where, name, f"expected a list of integers, got {values!r}")
    return [integer(v, where, name) for v in values]
