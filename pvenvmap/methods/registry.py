"""Reflection methods by name: the ``method=`` option's choices."""

from __future__ import annotations

from .base import Method

_METHODS: dict[str, type[Method]] = {}


def register(cls: type[Method]) -> type[Method]:
    """Make ``cls`` selectable as ``method=cls.name`` (usable as a decorator).

    Parameters
    ----------
    cls : type
        A :class:`~pvenvmap.methods.base.Method` subclass with a ``name``.

    Returns
    -------
    type
        ``cls``, unchanged.

    Raises
    ------
    TypeError
        ``cls`` is not a ``Method`` subclass.
    ValueError
        It has no name, or another class already has its name.
    """
    if not (isinstance(cls, type) and issubclass(cls, Method)):
        raise TypeError(f"a reflection method must subclass pvenvmap.methods.Method, got {cls!r}")
    if not cls.name:
        raise ValueError(f"{cls.__name__} needs a name to be registered")
    existing = _METHODS.get(cls.name)
    if existing is not None and existing is not cls:
        raise ValueError(f"method {cls.name!r} is already registered ({existing.__name__})")
    _METHODS[cls.name] = cls
    return cls


def unregister(name: str) -> None:
    """Withdraw ``method=name`` (reflections already made keep their method).

    Raises
    ------
    ValueError
        ``name`` is not registered.
    """
    if name not in _METHODS:
        raise ValueError(f"no reflection method {name!r}; registered: {names()}")
    del _METHODS[name]


def get(name: str) -> type[Method]:
    """The method class registered as ``name``.

    Raises
    ------
    ValueError
        No method has that name.
    """
    try:
        return _METHODS[name]
    except KeyError:
        raise ValueError(f"no reflection method {name!r}; registered: {names()}") from None


def names() -> tuple[str, ...]:
    """Names of the registered methods, in registration order."""
    return tuple(_METHODS)
