"""The package's exceptions. Each says what was wrong with which file, in the words
`mixsph` itself uses for the same input (a figure script prints it and exits 2)."""


class Error(Exception):
    """Bad input to the package: not a run, a damaged frame, a time outside the run."""


class RunError(Error):
    """A directory that is not a run, or a run without what was asked of it."""


class FrameError(Error):
    """A frame that cannot be read or fails the schema's checks."""


class ExtractError(Error):
    """An extraction that cannot be made from the frames given (no soil, a bad box)."""


class CampaignError(Error):
    """A manifest the queue refuses, or a queue that cannot be asked."""
