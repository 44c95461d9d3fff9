"""quadtune.ConfigError: a config the engine refused, with where and why."""

import re

# The CLI's located messages: "FILE:LINE:COLUMN: KEY = VALUE: RULE" or
# "FILE:LINE:COLUMN: KEY: RULE" (config/config_tree.h), and for an override
# "SOURCE: ...", SOURCE one of "--set KEY" (the CLI), "overrides['KEY']"
# (load_config's overrides, an element "[2]" after it) or "tune(seed=)"
# (an argument that sets a config key, which the rest then names).
_LOCATED = re.compile(
    r"^(?P<file>.+?):(?P<line>\d+):(?P<column>\d+): (?P<key>[^\s:=]+)"
    r"(?: = (?P<value>.*?))?: (?P<rule>.*)$",
    re.S,
)
_OVERRIDE = re.compile(
    r"^(?:--set '?(?P<key>[^\s:=']+)'?|overrides\['(?P<pykey>[^']+)'\](?:\[[^\]]*\])*"
    r"|\w+\(\w+=\)):? (?P<rest>.*)$",
    re.S,
)
_VALUE_RULE = re.compile(r"^(?P<key>[^\s:=]+) = (?P<value>.*?): (?P<rule>.*)$", re.S)


class ConfigError(ValueError):
    """A config file, an override or a gain that quadtune refuses.

    ``str(error)`` is the CLI's message, word for word. Where the message
    names them, the parts are attributes (``None`` otherwise):

    ``file``, ``line``, ``column``
        where the offending key or value is written (an override has no
        file: ``file`` is ``None`` and ``key`` is the override's path);
    ``key``
        the dotted path of the key (``simulation.time_step``);
    ``value``
        the value as written, when the rule is about a value;
    ``rule``
        what was expected (``must be > 0``, ``unknown key ...; did you mean``).
    """

    def __init__(self, message):
        super().__init__(message)
        self.message = message
        self.file = self.line = self.column = self.key = self.value = None
        self.rule = message
        m = _LOCATED.match(message)
        if m:
            self.file = m.group("file")
            self.line = int(m.group("line"))
            self.column = int(m.group("column"))
            self.key = m.group("key")
            self.value = m.group("value")
            self.rule = m.group("rule")
            return
        m = _OVERRIDE.match(message)
        if m:
            self.key = m.group("key") or m.group("pykey")
            self.rule = m.group("rest")
            v = _VALUE_RULE.match(self.rule)
            if v:
                self.key = self.key or v.group("key")
                self.value = v.group("value")
                self.rule = v.group("rule")
