"""truckdyn: an open simulator of heavy commercial vehicles.

SI units and ISO 8855 axes (x forward, y left, z up) everywhere inside; angles in radians
(only names ending ``_deg`` hold degrees).
"""

__version__ = "0.1.0"
