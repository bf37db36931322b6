"""The compiled module, with a clear message when it was not built."""

try:
    from . import _core
except ImportError as exc:  # pragma: no cover - only on a broken install
    raise ImportError(
        "clearance: the compiled module clearance/_core is missing or does not load "
        f"({exc}); run the main job from the README (bash tools/main-job.sh) to build "
        "and install it") from exc

InputError = _core.InputError
DeviceError = _core.DeviceError
