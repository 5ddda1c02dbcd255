"""mixsph's run directories and campaigns in Python (docs/python.md).

    import mixsph
    run = mixsph.Run("runs/submerged_loose_quick")
    print(run.runout())

`Run` reads a run directory (its config, status, series and frames), `mixsph.extract`
computes what `mixsph extract` does from the frames, with the same definitions, and
`Campaign` lists a manifest's cases with their parameters, states and runs. Pure Python
over numpy, h5py and PyYAML."""
from .campaign import Campaign, Case
from .deposit import DepositGrid, deposit_shape, surface_profile, wendland
from .errors import CampaignError, Error, ExtractError, FrameError, RunError
from .extract import Runout, TerzaghiColumn
from .frames import SCHEMA_VERSIONS, Frame, Phase, read_frame, read_walls
from .run import Run, read_series

__all__ = ["Run", "Campaign", "Case", "Frame", "Phase", "read_frame", "read_walls", "read_series", "Runout",
           "TerzaghiColumn", "DepositGrid", "surface_profile", "deposit_shape", "wendland",
           "SCHEMA_VERSIONS", "Error", "RunError", "FrameError", "ExtractError", "CampaignError"]
