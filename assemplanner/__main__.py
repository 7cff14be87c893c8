from assemplanner.cli.main import run

run()
