"""GPU objects made from snapshot items and kept by the item's key between frames."""


class KeyedGpuCache:
    """`get(item)` returns the GPU object for `item.key`, building it with `make(item)` once;
    `keep_only` drops what the current frame no longer uses."""

    def __init__(self, make):
        self._make = make
        self._items = {}

    def get(self, item):
        made = self._items.get(item.key)
        if made is None:
            made = self._make(item)
            self._items[item.key] = made
        return made

    def keep_only(self, keys):
        for key in set(self._items) - set(keys):
            del self._items[key]

    def clear(self):
        self._items.clear()
