from dxlcli.cli import main

main()
