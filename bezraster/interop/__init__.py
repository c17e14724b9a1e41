"""Adapters between bezraster's types and other libraries' (skia-python)."""
