"""The figures of rescue-sim, drawn from plain data: one implementation for `tools/plot`
(which reads a run's or a campaign's files) and `rescue.plot` (which has them in memory).

Three parts: reading files (files.py), the trace model of a run (model.py: typed events,
the links in use, isolations, the event log; what only the simulator knows is read from
the summary) and drawing (time_series.py: a run over time; drawing.py: the team in the
plane or in space, its animation, campaigns; colours.py: one colour per agent). They
import only matplotlib and the standard library, never the compiled package, so
`tools/plot` loads this package by path on a machine without the Python package.
"""
from .colours import adversary_dash, agent_colours
from .comparison import comparison_figure, short_labels
from .drawing import (TeamAnimation, metric_figure, roc_figure, save, save_animation, team_animation, team_figure,
                      view_limits)
from .files import read_campaign_dir, read_json, read_run, read_run_dir, sample_columns
from .model import (AXES, EVENT_TYPES, Event, PlotError, Run, default_instants, dos_windows, event_log,
                    events, frame_indices, in_dos, isolations, links_at, network_steps, position_at,
                    positions_at, residuals_of)
from .time_series import ZOOM_FRACTION, detection_phase_end, run_figure

__all__ = ["AXES", "EVENT_TYPES", "Event", "PlotError", "Run", "TeamAnimation", "ZOOM_FRACTION", "adversary_dash",
           "agent_colours", "comparison_figure", "short_labels", "default_instants", "detection_phase_end", "dos_windows", "event_log", "events",
           "frame_indices", "in_dos", "isolations", "links_at", "metric_figure", "network_steps", "position_at",
           "positions_at", "read_campaign_dir", "read_json", "read_run", "read_run_dir", "residuals_of", "roc_figure",
           "run_figure", "sample_columns", "save", "save_animation", "team_animation", "team_figure", "view_limits"]
