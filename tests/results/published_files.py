"""The files a successful run publishes, read from their one list, server/service/result_files.h
(kResultFiles), so that no test keeps a copy of it."""
import os
import re

HEADER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "server", "service",
                      "result_files.h")


def published_files():
    """The names in kResultFiles, in their order."""
    with open(HEADER) as header:
        text = header.read()
    table = text.split("kResultFiles[] = {", 1)[1].split("};", 1)[0]
    return re.findall(r'\{"([^"]+)",', table)
