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


class RunError(RuntimeError):
    """The run failed numerically (a non-finite state): the message names the time and the
    last event. The command line's exit status 1."""


def input_error(file: str, path: str, expected: str) -> InputError:
    """An InputError raised on the Python side, worded as the C++ side words them."""
    return InputError(f"{file or '<input>'}{': ' + path if path else ''}: {expected}", file, path, expected)
