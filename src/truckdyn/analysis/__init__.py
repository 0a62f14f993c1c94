"""The look layer on time histories: filters, sensor post-processing, metrics of the
standards, and comparison with measured data (``filters``, ``sensors``, ``metrics``,
``compare``; the command functions in ``cli``)."""
