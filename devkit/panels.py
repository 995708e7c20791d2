"""Drawing a Lucent panel without a window: a stand-in layout that records what is drawn."""


class PanelRecorder:
    """A panel layout that records the properties drawn (each must exist on its owner)."""

    def __init__(self, drawn):
        self.drawn = drawn
        self.use_property_split = False

    def prop(self, owner, name, **_kw):
        assert hasattr(owner, name), name
        self.drawn.append(name)

    def column(self, **_kw):
        return self

    def label(self, text="", **_kw):
        self.drawn.append(f"label:{text}")

    def row(self, **_kw):
        return self

    def prop_search(self, owner, name, search_owner, search_name, **_kw):
        assert hasattr(owner, name) and hasattr(search_owner, search_name), (name, search_name)
        self.drawn.append(f"{name} in {search_name}")

    def operator(self, idname, **_kw):
        self.drawn.append(f"operator:{idname}")
        return _OperatorProperties()


class _OperatorProperties:
    """What `layout.operator` returns: its properties, set by the panel."""
