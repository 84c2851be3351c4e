"""One colour per agent, the same in every panel and figure of a run: the cooperative
agents along viridis in id order, each adversary its own colour from six kept apart from
viridis and from each other (past six, the colours repeat with another dash pattern and
marker: the seventh adversary is red and dash-dotted)."""
import matplotlib.pyplot as plt

ADVERSARY_COLOURS = ("tab:red", "tab:orange", "magenta", "black", "tab:brown", "deepskyblue")
ADVERSARY_DASHES = ("--", "-.", (0, (1, 1)))
ADVERSARY_MARKERS = ("o", "s", "^")
FALSE_ALARM_COLOUR = "0.55"  # a detection or isolation of a cooperative agent


def agent_colours(n, adversaries):
    """[colour of agent i for i in 0..n-1]."""
    adversaries = sorted(set(adversaries))
    coop = [i for i in range(n) if i not in adversaries]
    cmap = plt.get_cmap("viridis")
    out = []
    for i in range(n):
        if i in adversaries:
            out.append(ADVERSARY_COLOURS[adversaries.index(i) % len(ADVERSARY_COLOURS)])
        else:
            out.append(cmap(0.9 * coop.index(i) / max(1, len(coop) - 1)))
    return out


def _round(i, adversaries):
    return (sorted(set(adversaries)).index(i) // len(ADVERSARY_COLOURS)) % len(ADVERSARY_DASHES)


def adversary_dash(i, adversaries):
    """The line style of adversary i's curves."""
    return ADVERSARY_DASHES[_round(i, adversaries)]


def adversary_marker(i, adversaries):
    """The marker of adversary i's points."""
    return ADVERSARY_MARKERS[_round(i, adversaries)]
