"""The errors `twolinks` raises: each says what was wrong and names the argument or field."""


class ParameterError(ValueError):
    """A parameter or argument broke its rule.

    Parameters
    ----------
    field : str
        The argument or the seed's symbol that was wrong (``"m_b"``, ``"I_b"``,
        ``"theta0"``, ``"rtol"``, ...).
    message : str
        What was wrong, starting with the field's name.

    Attributes
    ----------
    field : str
        As given.
    """

    def __init__(self, field: str, message: str) -> None:
        super().__init__(message)
        self.field = field


class IntegrationError(RuntimeError):
    """An integrator failed part-way (a state went non-finite, the step size collapsed)."""
