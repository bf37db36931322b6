"""The make functions: new objects in a document, each in one undo step
(Draft's draftmake): make_clearance, and the analysis kept in the document."""
