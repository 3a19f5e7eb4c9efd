"""Suite-wide pytest hooks."""


def pytest_collection_modifyitems(items):
    """Run the test files marked ``slow`` first, the rest in their usual order.

    Under ``pytest-xdist --dist loadfile`` (pyproject's addopts) the workers take whole files in
    collection order; a file of several minutes taken last would run alone at the end while the
    other worker idles. The sort is stable, so tests keep their order within a file.
    """
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
