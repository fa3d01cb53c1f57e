"""fairsep_analysis: flight analysis of recorded bags (metrics, decay bound, report, figures)."""
