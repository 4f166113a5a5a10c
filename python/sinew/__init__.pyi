import os
from typing import Any, Iterable, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str

Source = Union[str, bytes, bytearray, memoryview, os.PathLike[str]]
Pages = Union[None, int, Iterable[int]]
Dpi = Union[float, tuple[float, float]]

class PostScriptError(Exception):
    name: str
    command: str
    stack: list[str]
    report: str
    output: str
    def __init__(self, name: str, command: str, stack: list[str], report: str, output: str = ...) -> None: ...

class Interpreter:
    def __init__(
        self,
        *,
        dpi: Dpi = ...,
        size: Optional[tuple[int, int]] = ...,
        defines: Optional[dict[str, Any]] = ...,
        safer: bool = ...,
        readable_paths: Iterable[Union[str, os.PathLike[str]]] = ...,
        font_path: Iterable[Union[str, os.PathLike[str]]] = ...,
        max_memory_mb: float = ...,
        max_operations: int = ...,
        timeout: float = ...,
        threads: int = ...,
        antialias: bool = ...,
        linear_blend: bool = ...,
        transparent: bool = ...,
        draft: bool = ...,
        quiet: bool = ...,
        page_width_points: float = ...,
        page_height_points: float = ...,
    ) -> None: ...
    def run(self, code: Union[str, bytes]) -> str: ...
    def run_file(self, path: Union[str, os.PathLike[str]]) -> str: ...
    def render(self, source: Source, pages: Pages = ..., pixel_format: str = ...) -> list[npt.NDArray[Any]]: ...
    def write(self, source: Source, output_path: Union[str, os.PathLike[str]], device: str = ...) -> int: ...
    def reset(self) -> None: ...

def render(source: Source, dpi: Dpi = ..., pages: Pages = ..., pixel_format: str = ..., **options: Any) -> list[npt.NDArray[Any]]: ...
def run(code: Union[str, bytes], **options: Any) -> str: ...
def batch(files: Iterable[Union[str, os.PathLike[str]]], output: str = ..., jobs: Optional[int] = ...,
          report: Optional[str] = ..., options: Iterable[str] = ..., force: bool = ...,
          executable: Optional[str] = ...) -> list[dict[str, Any]]: ...
