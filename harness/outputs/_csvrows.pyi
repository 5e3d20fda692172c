def rows(values: object) -> bytes:
    """The CSV lines of a C-contiguous 2-D float64 array, each value ``"%.9g" % value``, NaN
    the empty field (a one-column NaN row ``""``), each row ending in a newline."""
