"""What the ``pvenvmap`` command runs, and the scenes it shows.

``cli``       the command line (``demo``, ``bench``, ``chart``)
``bench``     frame-cost ratios measured in one run
``chart``     error against frame time for every method
``measure``   one configuration's frame time and error against the truth
``scenes``    the demo, the coloured room, the chart's scenes
``readback``  the CPU-readback baseline method (registered by ``bench`` only)
"""
