class EkijokaError(Exception):
    """An error a user can fix: the message names the file (and line) and what to do."""
