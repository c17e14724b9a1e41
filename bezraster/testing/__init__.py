"""Test support that ships with the package: the independent exact-area oracle.

``bezraster.testing.oracle`` uses numpy and shapely only, never bezraster's
geometry, so that it stays an independent truth for the tests, the golden
generators (``goldens/``) and ``bezraster compare --oracle``.
"""
