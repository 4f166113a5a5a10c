# The extension module behind the sinew package (python/module.cpp); use sinew instead.
from typing import Any, Union

__version__: str

class Options:
    x_resolution: float
    y_resolution: float
    page_width_points: float
    page_height_points: float
    width_pixels: int
    height_pixels: int
    safer: bool
    readable_paths: list[str]
    font_path: list[str]
    max_memory_mb: float
    max_operations: int
    timeout: float
    threads: int
    antialias: bool
    linear_blend: bool
    transparent: bool
    draft: bool
    quiet: bool
    first_page: int
    last_page: int
    def __init__(self) -> None: ...
    def define(self, name: str, value: str, is_string: bool) -> None: ...

class Interpreter:
    def __init__(self, options: Options) -> None: ...
    def run(self, kind: str, source: Union[str, bytes], format: str = ...) -> dict[str, Any]: ...
    def write_pages_to(self, path: str, device: str) -> None: ...
    def discard_pages(self) -> None: ...
    def set_page_range(self, first: int, last: int) -> None: ...
    def reset(self) -> None: ...
